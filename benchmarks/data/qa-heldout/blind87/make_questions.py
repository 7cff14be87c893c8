"""Write questions.jsonl of the blind87 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def all_of(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


HSB4_TOOLS = ["bench vice", "seal sleeve", "seal press", "torque wrench", "open-end spanner", "hook spanner",
              "hydraulic test rig", "grease gun"]
PWH2_TOOLS = ["hub fixture", "bearing press", "seal driver", "torque wrench", "feeler gauge", "dial gauge"]
KNT6_TOOLS = ["assembly fixture", "bearing press", "soft mallet", "circlip pliers", "spring tensioner",
              "socket wrench", "grease gun", "hand crank"]
FSS3_TOOLS = ["spinner stand", "circlip pliers", "torque wrench", "socket wrench", "pin punch", "PTO test stand"]

HSB4_PARTS = ["p7801", "p7802", "p7803", "p7804", "p7805", "p7807", "p7808", "p7809", "p7810"]
PWH2_PARTS = ["p7821", "p7822", "p7823", "p7824", "p7805", "p7825", "p7826", "p7827", "p7828"]
KNT6_PARTS = ["p7841", "p7842", "p7843", "p7844", "p7806", "p7845", "p7846", "p7847", "p7848"]
FSS3_PARTS = ["p7861", "p7862", "p7806", "p7863", "p7848", "p7864", "p7865", "p7866", "p7867", "p7868"]

Q = [
    # first_last
    ("first_last", "Starting a fresh HSB4 stabiliser this morning, which operation do I begin with?",
     {"all": ["Clamp cylinder barrel"]}),
    ("first_last", "What's the last thing done on the press wheel hub PWH2 before it leaves the bench?",
     {"all": ["Spin check"]}),
    ("first_last", "KNT6 first step?", {"all": ["Mount knotter frame"]}),
    ("first_last", "We've had a few knotters come back from the field with dodgy knots and the foreman reckons "
     "somebody's been skipping the final stage of the build, so before I go and have a word, could you tell me "
     "what the final operation on the KNT6 knotter actually is?", {"all": ["Tie test"]}),
    ("first_last", "Which job opens the FSS3 spinner build?", {"all": ["Mount gearbox"]}),
    ("first_last", "What do you finish the HSB4 off with?", {"all": ["Grease ball joints"]}),
    # product_tools
    ("product_tools", "Can you list every tool I'll need to put together a hydraulic stabiliser HSB4?",
     {"all": HSB4_TOOLS}),
    ("product_tools", "I'm setting up a bench for the PWH2 hubs tomorrow, what tools want laying out?",
     {"all": PWH2_TOOLS}),
    ("product_tools", "Tools for the baler knotter KNT6, all of them please.", {"all": KNT6_TOOLS}),
    ("product_tools", "Which tools does the fertiliser spreader spinner FSS3 call for?", {"all": FSS3_TOOLS}),
    ("product_tools", "Our torque wrench has gone off for calibration and I've got an FSS3 to build, "
     "does that job need one?", {"yes": True}),
    # product_parts
    ("product_parts", "What parts go into HSB4? Part numbers please.", {"ids": HSB4_PARTS}),
    ("product_parts", "Give me the full parts list for the press wheel hub PWH2.", {"ids": PWH2_PARTS}),
    ("product_parts", "Stores want a pick list for one KNT6 knotter, which parts should they pull?",
     {"ids": KNT6_PARTS}),
    ("product_parts", "Which part numbers make up an FSS3?", {"ids": FSS3_PARTS}),
    # before_after
    ("before_after", "On HSB4, what has to be done before I'm allowed to fit the ball end eye?",
     {"all": ["Press rod seal", "Bolt rear clevis", "Screw in hose adaptors"],
      "none": ["Pressure test", "Grease ball joints"]}),
    ("before_after", "Once the piston rod's in on the HSB4, which step comes straight after that?",
     {"all": ["Press rod seal"], "none": ["Bolt rear clevis", "Screw in hose adaptors"]}),
    ("before_after", "On PWH2, is it OK to bolt the wheel arm on before the inner bearing has been pressed in?",
     {"yes": True}),
    ("before_after", "The lad on the PWH2 line wants to put the press wheel on early to save time, but what all "
     "needs to be finished before the press wheel itself can go on?",
     {"all": ["Mount hub housing", "Press inner bearing", "Press outer bearing", "Fit cassette seal",
              "Bolt wheel arm"], "none": ["Set scraper", "Spin check"]}),
    ("before_after", "On the knotter KNT6, what comes next once the bill hook's been fitted?",
     {"all": ["Fit twine holder"], "none": ["Insert knotter shaft", "Tie test"]}),
    ("before_after", "Which steps on the FSS3 have to be done before the deflector guard goes on?",
     {"all": ["Mount gearbox", "Mount spinner disc", "Bolt on vanes", "Fit agitator"],
      "none": ["Fit drive shaft", "Spin test"]}),
    ("before_after", "After mounting the spinner disc on FSS3, what's the very next step that depends on it?",
     {"all": ["Bolt on vanes"], "none": ["Fit drive shaft", "Fit agitator"]}),
    # times
    ("times", "How long is step 4 on HSB4 meant to take?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Roughly what's the total build time for one HSB4 stabiliser, all steps added up?",
     {"pattern": r"\b540\b|\b9 min"}),
    ("times", "How long does pressing the outer bearing take on the PWH2?", {"pattern": r"\b35\b"}),
    ("times", "What time is allowed for op 70 on PWH2?", {"pattern": r"\b45\b"}),
    ("times", "Add up all the PWH2 times for me, how long's a whole hub?", {"pattern": r"\b300\b|\b5 min"}),
    ("times", "FSS3, how long should it take to get the vanes bolted on?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "I'm trying to work out how many spinners we can turn out before harvest, so what does the "
     "fertiliser spreader spinner FSS3 take start to finish if you add every step together?",
     {"pattern": r"\b720\b|\b12 min"}),
    # counts
    ("counts", "How many steps are there in the HSB4 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools do I need for the FSS3?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers go into the KNT6?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Number of steps on FSS3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many wheel nuts does a PWH2 press wheel hub take?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many separate tools are called for across the PWH2 build?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which of our products need the torque wrench?",
     {"pattern": all_of("hsb4", "pwh2", "fss3"), "none": ["KNT6"]}),
    ("products_using", "The bearing press is going in for a service next week, which builds will that hold up?",
     {"pattern": all_of("pwh2", "knt6"), "none": ["HSB4", "FSS3"]}),
    ("products_using", "What products get greased with the grease gun?",
     {"pattern": all_of("hsb4", "knt6"), "none": ["PWH2", "FSS3"]}),
    ("products_using", "We're short of circlips p7806, which products use them?",
     {"pattern": all_of("knt6", "fss3"), "none": ["HSB4", "PWH2"]}),
    ("products_using", "Where does p7805 get used?",
     {"pattern": all_of("hsb4", "pwh2"), "none": ["KNT6", "FSS3"]}),
    ("products_using", "Which assemblies call for a socket wrench?",
     {"pattern": all_of("knt6", "fss3"), "none": ["HSB4", "PWH2"]}),
    # loose_step
    ("loose_step", "What tool do I use for the bit on the HSB4 where the rod seal and the wiper get pushed into "
     "the gland?", {"all": ["seal press"]}),
    ("loose_step", "On PWH2, which step number is the one where you knock the cassette seal into the hub mouth?",
     {"pattern": r"\b4\b|\b40\b"}),
    ("loose_step", "On the knotter, what tool is used when the twine disc and its little spring go on?",
     {"all": ["spring tensioner"]}),
    ("loose_step", "FSS3, the job where the agitator gets pinned onto the top shaft of the gearbox, how long is "
     "that?", {"pattern": r"\b60\b|\b1 min"}),
    ("loose_step", "On the stabiliser, what kit do they use when it gets pumped up to 200 bar and checked for "
     "leaks?", {"all": ["hydraulic test rig"]}),
    ("loose_step", "PWH2 again, when you're spinning the wheel by hand looking at the run-out, what gauge is "
     "that?", {"all": ["dial gauge"]}),
    # part_ref
    ("part_ref", "What is p7824 for?", {"all": ["cassette seal"]}),
    ("part_ref", "How many of p7865 go on each FSS3?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "Which step fits p7847 on the knotter?", {"all": ["Mount knife arm"]}),
    ("part_ref", "Found a bag of p7809 on the floor, what are they?", {"all": ["hose adaptor"]}),
    ("part_ref", "How many p7805 bolts go into one HSB4?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does the tie test on the KNT6 take?", {"refuse": True}),
    ("refuse", "What torque do the wheel nuts on the PWH2 get done up to?", {"refuse": True}),
    ("refuse", "Which grade of grease should go in the HSB4 ball joints?", {"refuse": True}),
    ("refuse", "I need a cycle time for the baler knotter KNT6 for the planning sheet, what is it?",
     {"refuse": True}),
    ("refuse", "Who supplies the spinner discs for FSS3?", {"refuse": True}),
    ("refuse", "How many HSB4 stabilisers are we supposed to build in a shift?", {"refuse": True}),
    ("refuse", "The accounts office keeps ringing me about costs, so what does one spreading vane for the "
     "FSS3 actually cost us?", {"refuse": True}),
    ("refuse", "What oil is the FSS3 angle gearbox filled with?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
