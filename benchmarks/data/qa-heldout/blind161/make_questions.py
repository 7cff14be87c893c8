"""Write questions.jsonl of the blind161 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the yaw brake caliper?", {"all": ["Load caliper housing"]}),
    ("first_last", "On AMB2, which operation closes out the job?", {"all": ["Continuity test"]}),
    ("first_last", "pitch seal carrier - once everything else is done, what's the final operation?", {"all": ["Leak check"]}),
    ("first_last", "Where does the ALH3 routing start, which op comes first?", {"all": ["Load base housing"]}),
    ("first_last", "Not counting the pressure test, what's the last operation on YBC4?", {"all": ["Install bleed screw"]}),
    ("first_last", "what does the anemometer mount bracket start with", {"all": ["Clamp bracket"]}),
    # product_tools
    ("product_tools", "Which tools does the pitch seal carrier PSC8 need?",
     {"all": ["assembly fixture", "seal press", "hydraulic press", "seal pick", "torque wrench", "leak tester"]}),
    ("product_tools", "Besides the torque wrench, what other tools are used on AMB2?",
     {"all": ["bench vice", "spanner", "cable tie gun", "crimp tool", "multimeter"]}),
    ("product_tools", "List every tool for the caliper YBC4 other than the fixture it sits in.",
     {"all": ["seal pick", "hydraulic press", "pad installer", "torque wrench", "hydraulic test bench"]}),
    ("product_tools", "What tooling do I have to lay out at the station for the aviation warning light?",
     {"all": ["assembly fixture", "torque driver", "crimp tool", "seal pick", "spanner", "light test rig"]}),
    ("product_tools", "Is there any step on PSC8 that doesn't need a tool at all?",
     {"yes": True, "all": ["Grease seal lips"]}),
    # product_parts
    ("product_parts", "Which parts does ALH3 take, not counting the base housing?",
     {"ids": ["p9671", "p9672", "p9673", "p9674", "p9675", "p9676"]}),
    ("product_parts", "Give me the complete parts list for the anemometer mount bracket.",
     {"ids": ["p9660", "p9661", "p9662", "p9663", "p9664", "p9665", "p9666"]}),
    ("product_parts", "PSC8: what parts go in other than the M8 screws?",
     {"ids": ["p9650", "p9651", "p9652", "p9653", "p9654", "p9655"]}),
    ("product_parts", "What part numbers make up the yaw brake caliper?",
     {"ids": ["p9640", "p9641", "p9642", "p9643", "p9644", "p9645", "p9646"]}),
    # before_after
    ("before_after", "On YBC4, which steps come directly before the retaining plate gets bolted on?",
     {"all": ["Press pistons", "Fit brake pads"], "none": ["Pressure test", "Install bleed screw"]}),
    ("before_after", "Do the brake pads on the caliper have to wait until the pistons are pressed in?",
     {"yes": False}),
    ("before_after", "Everything that has to be finished, directly or indirectly, before the clamp ring is bolted on the PSC8?",
     {"all": ["Mount carrier ring", "Press lip seal", "Fit wear sleeve", "Insert O-rings", "Grease seal lips"],
      "none": ["Leak check"]}),
    ("before_after", "pitch seal carrier: what can start right after the carrier ring is mounted?",
     {"all": ["Press lip seal", "Fit wear sleeve", "Insert O-rings"],
      "none": ["Grease seal lips", "Bolt clamp ring", "Leak check"]}),
    ("before_after", "What immediately follows op 30 on the ALH3?",
     {"all": ["Seal cable gland"], "none": ["Fit lens dome", "Mount LED board", "Fit dome gasket"]}),
    ("before_after", "Before the lens dome goes on the warning light, which ops must be complete, apart from loading the housing?",
     {"all": ["Mount LED board", "Fit dome gasket"],
      "none": ["Connect power lead", "Seal cable gland", "Light function test"]}),
    ("before_after", "AMB2 - what's done right after the U-bolts are fitted?",
     {"all": ["Mount sensor arm"], "none": ["Route sensor cable", "Continuity test", "Bond earth strap"]}),
    # times
    ("times", "How long does pressing the pistons take on the yaw brake caliper?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Total time for YBC4, all steps together?", {"pattern": r"\b545\b"}),
    ("times", "Step 3 of AMB2, how many seconds is that?", {"pattern": r"\b75\b"}),
    ("times", "What's the total work content of the anemometer bracket if you leave out the continuity test?",
     {"pattern": r"\b285\b|4\.75 min"}),
    ("times", "Duration of op 70 on ALH3?", {"pattern": r"\b150\b|2\.5 min"}),
    ("times", "how long is the bit where the lens dome gets screwed onto the aviation light",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "How much time does the whole ALH3 routing add up to?", {"pattern": r"\b540\b|\b9 min"}),
    # counts
    ("counts", "How many steps does PSC8 have, leaving out the leak check?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M12 socket head screws go into the caliper?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different tools does the anemometer mount bracket use?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of cable ties needed for AMB2?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many M4 screws in total does one ALH3 take?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers are in the pitch seal carrier?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use a torque wrench?",
     {"all": ["YBC4", "AMB2", "PSC8"], "none": ["ALH3"]}),
    ("products_using", "Where else is the seal pick needed, apart from the yaw brake caliper?",
     {"all": ["PSC8", "ALH3"], "none": ["AMB2"]}),
    ("products_using", "Which products contain part p9656?", {"all": ["AMB2", "PSC8"], "none": ["YBC4", "ALH3"]}),
    ("products_using", "Is the crimp tool used on anything other than the aviation warning light?",
     {"yes": True, "all": ["AMB2"]}),
    ("products_using", "what products need the hydraulic press", {"all": ["YBC4", "PSC8"], "none": ["AMB2", "ALH3"]}),
    ("products_using", "On which products is a spanner used?", {"all": ["AMB2", "ALH3"], "none": ["YBC4", "PSC8"]}),
    # loose_step
    ("loose_step", "In the pitch seal carrier, what tool is used for the bit where the seal gets pressed into the groove?",
     {"all": ["seal press"]}),
    ("loose_step", "On the caliper, which part goes in when the little vent screw is put into the top port?",
     {"ids": ["p9646"]}),
    ("loose_step", "For AMB2, the step where the cable gets tied along the arm: what tool do they use?",
     {"all": ["cable tie gun"]}),
    ("loose_step", "ALH3: what's the operation called where they crimp the lead onto the board?",
     {"all": ["Connect power lead"]}),
    ("loose_step", "PSC8, after the lips are greased by hand, what's the next operation?",
     {"all": ["Bolt clamp ring"], "none": ["Leak check"]}),
    ("loose_step", "For the earth bonding on the anemometer bracket, which tool is needed?", {"all": ["crimp tool"]}),
    # part_ref
    ("part_ref", "What is p9653 for?", {"all": ["O-ring"]}),
    ("part_ref", "How many of p9642 go in the caliper?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p9672 - which operations on the warning light use it?", {"all": ["Mount LED board", "Fit lens dome"]}),
    ("part_ref", "what's part p9665", {"all": ["cable tie"]}),
    ("part_ref", "Which step needs p9674?", {"all": ["Fit dome gasket"]}),
    # refuse
    ("refuse", "How long does greasing the seal lips take on the pitch seal carrier?", {"refuse": True}),
    ("refuse", "What torque are the M12 socket head screws on the yaw brake caliper tightened to?", {"refuse": True}),
    ("refuse", "What test pressure is used in the YBC4 pressure test?", {"refuse": True}),
    ("refuse", "Who supplies the cup anemometer for AMB2?", {"refuse": True}),
    ("refuse", "What's the total assembly time for the pitch seal carrier?", {"refuse": True}),
    ("refuse", "What flash rate does the ALH3 light have to pass at the function test?", {"refuse": True}),
    ("refuse", "How many anemometer brackets are built per shift?", {"refuse": True}),
    ("refuse", "What colour is the lens dome on the aviation warning light?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
