"""Write questions.jsonl of the blind480 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products: RTS4 (ratchet tie-down strap), CBK7 (cam buckle), ERS8 (endless ratchet strap, no times,
document order), CBS5 (cam buckle strap).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs each product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


RTS4_TOOLS = ["assembly fixture", "spring hook", "rivet press", "circlip pliers", "bar-tack sewing machine", "load test rig"]
CBK7_TOOLS = ["assembly fixture", "cam setting gauge", "spring hook", "arbor press", "rivet press", "load test rig"]
ERS8_TOOLS = ["assembly fixture", "rivet press", "spring hook", "circlip pliers", "webbing guide",
              "bar-tack sewing machine", "load test rig"]
CBS5_TOOLS = ["hot knife", "webbing guide", "bar-tack sewing machine", "rivet press", "label printer", "load test rig"]

Q = [
    # first_last
    ("first_last", "I'm standing at the RTS4 ratchet strap station with an empty fixture, what's the very first thing that happens?",
     {"all": ["Mount ratchet frame"]}),
    ("first_last", "cam buckle CBK7 - which operation starts the build?", {"all": ["Load buckle frame"]}),
    ("first_last", "For the CBS5 cam strap, what op does the routing begin with?", {"all": ["Cut webbing"]}),
    ("first_last", "Customer asked what the final check on an ERS8 endless strap is before it ships. What's the last step?",
     {"all": ["Release check"]}),
    ("first_last", "What's the last thing done to a RTS4 before it leaves the line?", {"all": ["Pull test"]}),
    ("first_last", "On CBK7, which step closes out the assembly?", {"all": ["Grip test"]}),
    # product_tools
    ("product_tools", "I'm setting up a cell to build RTS4 tie-down straps. Which tools do I need to have there?",
     {"all": RTS4_TOOLS}),
    ("product_tools", "Give me the complete tool list for assembling the CBK7 buckle.", {"all": CBK7_TOOLS}),
    ("product_tools", "We're moving ERS8 to another plant, what equipment goes with it? All the tools please.",
     {"all": ERS8_TOOLS}),
    ("product_tools", "what tools are used across the whole CBS5 routing", {"all": CBS5_TOOLS}),
    ("product_tools", "Quick one: does the CBK7 cam buckle need circlip pliers anywhere?", {"yes": False}),
    # product_parts
    ("product_parts", "Kitting the RTS4 ratchet strap, which part numbers do I pull from stores?",
     {"ids": ["p13340", "p13341", "p13342", "p13343", "p13344", "p13345", "p13346", "p13347", "p13348"]}),
    ("product_parts", "Bill of materials for CBK7 - list every part that goes in.",
     {"ids": ["p13349", "p13350", "p13351", "p13352", "p13353", "p13343"]}),
    ("product_parts", "Which parts make up an ERS8 endless ratchet strap?",
     {"ids": ["p13340", "p13354", "p13343", "p13341", "p13344", "p13345", "p13355", "p13356"]}),
    ("product_parts", "What components does the CBS5 strap consume?",
     {"ids": ["p13357", "p13358", "p13359", "p13343", "p13356"]}),
    # before_after
    ("before_after", "On the RTS4 line the spindle won't go in yet. What has to be finished before the spindle can be inserted?",
     {"all": ["Fit pawl spring", "Rivet handle"], "none": ["Sew fixed end", "Pull test"]}),
    ("before_after", "RTS4 question from the floor: does fitting the pawl spring have to wait until the handle has been riveted?",
     {"yes": False}),
    ("before_after", "Before the J-hooks get sewn on an RTS4, everything that has to be done earlier in the sequence, please.",
     {"all": ["Mount ratchet frame", "Fit pawl spring", "Rivet handle", "Insert spindle", "Sew fixed end"],
      "none": ["Pull test"]}),
    ("before_after", "Once the axle pin has been pressed on a CBK7, which operation follows it directly?",
     {"all": ["Rivet cover plate"], "none": ["Load buckle frame"]}),
    ("before_after", "If the torsion spring hasn't gone in yet on CBK7, which later steps are held up by that, all the way to the end?",
     {"all": ["Press axle pin", "Rivet cover plate", "Grip test"], "none": ["Place toothed cam"]}),
    ("before_after", "On CBS5 I want to sew the load label on. What needs doing before that?",
     {"all": ["Sew buckle loop", "Print load label"], "none": ["Fit end protector", "Grip test"]}),
    ("before_after", "ERS8 strap: the webbing has just been threaded. What do I do next?",
     {"all": ["Bar-tack tail"], "none": ["Rivet long handle"]}),
    # times
    ("times", "How long is step 6 on the RTS4?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "Roughly what's the total assembly time for one RTS4 ratchet strap, all steps added up?",
     {"pattern": r"\b440\b|7\s*min\w*\s*(and\s*)?20"}),
    ("times", "On RTS4, the test where the strap is tensioned to check the pawl holds: how much time is allotted?",
     {"pattern": r"\b75\b|1\.25\s*min|1\s*min\w*\s*(and\s*)?15"}),
    ("times", "CBK7 cover plate riveting, how many seconds does that take?", {"pattern": r"\b45\b"}),
    ("times", "What's the total work content of a CBK7 cam buckle?", {"pattern": r"\b195\b|3\s*min\w*\s*(and\s*)?15"}),
    ("times", "Time for op 30 on the CBS5 routing?", {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "If one person builds a CBS5 start to finish, how long does it take in total?",
     {"pattern": r"\b420\b|\b7\s*min"}),
    # counts
    ("counts", "How many steps are in the ERS8 instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations does it take to put a CBK7 together?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the CBS5 routing call for?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers go into an RTS4?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Count of parts on the CBS5 cam buckle strap?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "For the ERS8, how many different tools are needed in total?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Our circlip pliers are out for repair. Which products can't be built without them?",
     {"pattern": every("RTS4", "ERS8"), "none": ["CBK7", "CBS5"]}),
    ("products_using", "Which of our products use the webbing guide?",
     {"pattern": every("ERS8", "CBS5"), "none": ["RTS4", "CBK7"]}),
    ("products_using", "The bar-tack sewing machine is down for a needle change - which products are affected?",
     {"pattern": every("RTS4", "ERS8", "CBS5"), "none": ["CBK7"]}),
    ("products_using", "Which products need a spring hook at some step?",
     {"pattern": every("RTS4", "CBK7", "ERS8"), "none": ["CBS5"]}),
    ("products_using", "We're short on p13356. Which products does that hit?",
     {"pattern": every("ERS8", "CBS5"), "none": ["RTS4", "CBK7"]}),
    ("products_using", "Supplier recall on rivet p13343 - which products use it?",
     {"pattern": every("RTS4", "CBK7", "ERS8", "CBS5")}),
    # loose_step
    ("loose_step", "On RTS4, which step is it where the short strap gets stitched round the frame bar?",
     {"all": ["Sew fixed end"]}),
    ("loose_step", "CBK7: what tool is used where the pin goes through the frame, cam and spring?",
     {"all": ["arbor press"]}),
    ("loose_step", "For the CBS5, what do they use to seal the ends of the webbing?", {"all": ["hot knife"]}),
    ("loose_step", "ERS8 - at which step does the label get stitched onto the webbing?", {"all": ["Sew load label"]}),
    ("loose_step", "On the cam buckle CBK7, what tool do I use for hooking on the spring with its long leg against the frame?",
     {"all": ["spring hook"]}),
    ("loose_step", "CBS5: which operation is the one where the loose end gets a protector slipped over it, and what tool does it need?",
     {"all": ["Fit end protector", "rivet press"]}),
    # part_ref
    ("part_ref", "What is p13358 and where is it used?", {"all": ["cam buckle"], "pattern": r"\bCBS5\b"}),
    ("part_ref", "How many of p13347 go on one RTS4?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p13352?", {"all": ["Press axle pin"]}),
    ("part_ref", "How many p13343 does a CBK7 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's p13355 for", {"all": ["endless webbing"], "pattern": r"\bERS8\b"}),
    # refuse
    ("refuse", "How long does it take to assemble one ERS8 endless ratchet strap?", {"refuse": True}),
    ("refuse", "What's the cycle time of the release check on the ERS8?", {"refuse": True}),
    ("refuse", "Who supplies the J-hooks for the RTS4 straps?", {"refuse": True}),
    ("refuse", "What thread colour is loaded in the bar-tack sewing machine?", {"refuse": True}),
    ("refuse", "What force should the rivet press be set to for the CBK7 cover plate?", {"refuse": True}),
    ("refuse", "Who has to sign off the pull test record on RTS4?", {"refuse": True}),
    ("refuse", "What does one CBK7 cam buckle cost us?", {"refuse": True}),
    ("refuse", "What's the rated lashing capacity of the ERS8 strap?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
