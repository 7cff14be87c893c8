"""Write questions.jsonl of the blind105 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products use whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


GBL7_TOOLS = ["latch fixture", "pawl tweezers", "pin press", "spring hook", "button jig", "torque driver", "latch tester"]
HRG3_TOOLS = ["sleeve nest", "spring pliers", "clip press", "bushing press", "torque driver", "label printer", "force gauge"]
AVL5_TOOLS = ["vent fixture", "blade jig", "clip press", "flap pliers", "torque driver", "airflow tester"]
AGH2_TOOLS = ["handle fixture", "damper press", "spring hook", "pin press", "clip press", "trim tool", "inspection gauge"]

Q = [
    # first_last
    ("first_last", "Customer asks: what's the very first thing that gets done when the GBL7 glove box latch is built?",
     {"all": ["Load latch housing"]}),
    ("first_last", "Question from the dealer - which operation closes out the AVL5 vent louvre assembly?",
     {"all": ["Airflow check"]}),
    ("first_last", "Line lead on nights wants to know what the last job on the headrest sleeve HRG3 is before it goes in the box.",
     {"all": ["Push-out force test"]}),
    ("first_last", "Field rep is asking what you start with on the AGH2 grab handle",
     {"all": ["Load handle grip"]}),
    ("first_last", "Customer asks: how does the GBL7 routing finish up, i.e. what's the final step?",
     {"all": ["Function test"]}),
    ("first_last", "From a supplier audit: 'Please state operation one of the headrest guide sleeve HRG3.'",
     {"all": ["Load sleeve body"]}),
    # product_tools
    ("product_tools", "Customer is setting up a second station for the glove box latch GBL7 and asks for the full list of tools they'll need.",
     {"all": GBL7_TOOLS}),
    ("product_tools", "Question from the dealer - what tooling does the HRG3 headrest guide sleeve call for, all of it please?",
     {"all": HRG3_TOOLS}),
    ("product_tools", "Which tools are used across the whole AVL5 air vent build?",
     {"all": AVL5_TOOLS}),
    ("product_tools", "Customer asks: 'we are quoting the roof grab handle AGH2, can you send every tool in its routing?'",
     {"all": AGH2_TOOLS}),
    ("product_tools", "On HRG3, is there a tool that shows up at more than one operation? Which one?",
     {"all": ["clip press"], "none": ["sleeve nest", "spring pliers", "bushing press", "label printer", "force gauge"]}),
    # product_parts
    ("product_parts", "Customer wants the complete parts list for one GBL7 glove box latch, with part numbers.",
     {"ids": ["p9401", "p9402", "p9403", "p9404", "p9405", "p9406", "p9407", "p9410"]}),
    ("product_parts", "Dealer asks: which part numbers go into the headrest guide sleeve HRG3?",
     {"ids": ["p9410", "p9411", "p9412", "p9413", "p9414", "p9415", "p9416", "p9417"]}),
    ("product_parts", "Can you list every part that ends up in an AVL5 air vent?",
     {"ids": ["p9410", "p9421", "p9422", "p9423", "p9424", "p9425", "p9426", "p9427"]}),
    ("product_parts", "Purchasing forwarded this: 'what components does the AGH2 roof grab handle consist of?'",
     {"ids": ["p9431", "p9432", "p9433", "p9434", "p9435", "p9436"]}),
    # before_after
    ("before_after", "Customer asks: on the GBL7 latch, what has to be done right before the cover plate gets screwed down?",
     {"all": ["Fit torsion spring", "Mount push button"], "none": ["Function test"]}),
    ("before_after", "Which operations on GBL7 depend on the push button being mounted, either directly or further down the line?",
     {"all": ["Screw cover plate", "Function test"],
      "none": ["Fit torsion spring", "Press pivot pin", "Insert latch pawl"]}),
    ("before_after", "Question from the plant - on HRG3, does the bushing have to be pressed before the release button is snapped on?",
     {"yes": False}),
    ("before_after", "HRG3: everything that must already be finished before the detent plate can be screwed on?",
     {"all": ["Load sleeve body", "Insert locking spring", "Snap release button", "Press bushing"],
      "none": ["Fit trim cap", "Apply part label", "Push-out force test"]}),
    ("before_after", "AVL5 vent - once the thumbwheel is clipped in, which step comes next?",
     {"all": ["Fit shut-off flap"], "none": ["Fit link bar", "Airflow check"]}),
    ("before_after", "Customer asks: 'can we put the bezel on the AVL5 before the link bar is fitted?'",
     {"yes": False}),
    ("before_after", "What follows straight after the damper is pressed in on the AGH2 handle?",
     {"all": ["Fit hinge springs"], "none": ["Press hinge pins", "Load handle grip"]}),
    # times
    ("times", "How long does fitting the torsion spring take on the glove box latch?",
     {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "Customer asks for the total assembly time of one GBL7 latch, all steps added up.",
     {"pattern": r"\b360\b|\b6(\.0)? ?min"}),
    ("times", "Dealer wants the time for op 50 on HRG3.",
     {"pattern": r"\b40\b"}),
    ("times", "What's the overall build time for the HRG3 headrest sleeve?",
     {"pattern": r"\b200\b"}),
    ("times", "how long is the final inspection on the AGH2 grab handle",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Customer asks: from loading the grip to the end of inspection, how much time does one AGH2 take?",
     {"pattern": r"\b285\b|\b4\.75 ?min"}),
    ("times", "Step 3 of the grab handle AGH2 - how many seconds is that?",
     {"pattern": r"\b60\b"}),
    # counts
    ("counts", "How many steps are there in the GBL7 routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Customer asks how many operations the headrest guide sleeve HRG3 goes through.",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Question from the dealer - how many louvre blades are in one AVL5 vent?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different part numbers make up the AGH2 roof grab handle?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "For the AVL5 vent, how many distinct tools does the operator need?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many M4 screws go into one HRG3 sleeve?",
     {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Customer asks which of our interior parts are built with the torque driver.",
     {"pattern": has("GBL7", "HRG3", "AVL5"), "none": ["AGH2"]}),
    ("products_using", "Which products need the clip press?",
     {"pattern": has("HRG3", "AVL5", "AGH2"), "none": ["GBL7"]}),
    ("products_using", "Maintenance is sending the spring hook out for repair - which products does that hit?",
     {"pattern": has("GBL7", "AGH2"), "none": ["HRG3", "AVL5"]}),
    ("products_using", "Question from the toolroom: what products is the pin press used on?",
     {"pattern": has("GBL7", "AGH2"), "none": ["HRG3", "AVL5"]}),
    ("products_using", "Supplier of the M4 screws p9410 is late. Which products use that part?",
     {"pattern": has("GBL7", "HRG3", "AVL5"), "none": ["AGH2"]}),
    ("products_using", "The label printer is down - which product is affected?",
     {"pattern": has("HRG3"), "none": ["GBL7", "AVL5", "AGH2"]}),
    # loose_step
    ("loose_step", "Customer asks about the bit on the glove box latch where the little spring gets hooked onto the pawl - which step is that?",
     {"all": ["Fit torsion spring"]}),
    ("loose_step", "HRG3: when the PTFE sleeve thing gets pushed into the bore, what tool do they use for it?",
     {"all": ["bushing press"]}),
    ("loose_step", "On the vent, when the flap that shuts off the air goes in, which parts are needed for that step?",
     {"ids": ["p9425", "p9426"]}),
    ("loose_step", "AGH2 - the step where the clips get snapped onto the feet, how long does that take?",
     {"pattern": r"\b25\b"}),
    ("loose_step", "GBL7, the part where the button is clicked into the front with its spring: what tool is used there?",
     {"all": ["button jig"]}),
    ("loose_step", "On the headrest sleeve, what happens after the sticker goes on?",
     {"all": ["Push-out force test"]}),
    # part_ref
    ("part_ref", "Dealer asks: what is p9432 for?",
     {"all": ["rotary damper"]}),
    ("part_ref", "How many of part p9433 go into one grab handle?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step installs p9414?",
     {"all": ["Press bushing"]}),
    ("part_ref", "Customer quotes part number p9426 and wants to know what it is.",
     {"all": ["flap bushing"]}),
    ("part_ref", "how many p9422 per vent",
     {"pattern": r"\b5\b|\bfive\b"}),
    # refuse
    ("refuse", "Customer asks how long the AVL5 air vent takes to assemble in total.",
     {"refuse": True}),
    ("refuse", "How many seconds does clipping the thumbwheel on the AVL5 take?",
     {"refuse": True}),
    ("refuse", "What torque are the M4 screws on the GBL7 cover plate tightened to?",
     {"refuse": True}),
    ("refuse", "Question from the dealer - what material is the latch pawl in the GBL7 made of?",
     {"refuse": True}),
    ("refuse", "Who supplies the rotary damper for the AGH2 grab handle?",
     {"refuse": True}),
    ("refuse", "Customer asks what one HRG3 headrest guide sleeve costs.",
     {"refuse": True}),
    ("refuse", "What push-out force does the HRG3 have to reach to pass the test?",
     {"refuse": True}),
    ("refuse", "What is the first operation on the SBB9 seat belt buckle?",
     {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), Counter(c for c, _, _ in Q))
