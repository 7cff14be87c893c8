"""Write questions.jsonl of the blind706 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that every product ID appears as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


JGA4_TOOLS = ["locating fixture", "seal press", "boot expander", "ring pliers", "torque driver", "knob press",
              "leak tester"]
ALK7_TOOLS = ["lock nest", "bolt guide", "spring hook", "pin press", "torque driver", "label printer", "force gauge"]
JGB2_TOOLS = ["locating fixture", "seal press", "boot expander", "clamp crimper", "torque driver", "leak tester"]
ALF3_TOOLS = ["lock nest", "bolt guide", "ball feeder", "spring hook", "torque driver", "force gauge"]

JGA4_PARTS = ["p17120", "p17121", "p17122", "p17123", "p17124", "p17125", "p17126"]
ALK7_PARTS = ["p17127", "p17128", "p17129", "p17130", "p17131", "p17132", "p17125", "p17133"]
JGB2_PARTS = ["p17134", "p17135", "p17122", "p17136", "p17124", "p17125"]
ALF3_PARTS = ["p17137", "p17128", "p17138", "p17139", "p17132", "p17125"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the JGA4 gaiter?", {"all": ["Mount gaiter flange"]}),
    ("first_last", "Which op closes out the ALK7 routing?", {"all": ["Function test"]}),
    ("first_last", "On the heavy-duty gaiter JGB2, what's the last job before it leaves the station?",
     {"all": ["Leak test"]}),
    ("first_last", "ALF3 flip-up lock - where does the assembly start?", {"all": ["Load lock housing"]}),
    ("first_last", "final operation for alf3?", {"all": ["Flip test"]}),
    ("first_last", "What do we do at step one on JGB2?", {"all": ["Mount gaiter flange"]}),
    # product_tools
    ("product_tools", "List every tool I need at the line for JGA4.", {"all": JGA4_TOOLS}),
    ("product_tools", "What tooling does the ALK7 armrest lock call for?", {"all": ALK7_TOOLS}),
    ("product_tools", "Which tools show up anywhere in the JGB2 instruction?", {"all": JGB2_TOOLS}),
    ("product_tools", "For the flip-up armrest lock, what equipment do the operators use?",
     {"all": ALF3_TOOLS, "none": ["pin press", "label printer"]}),
    ("product_tools", "Which tool does JGB2 use in two different steps?", {"all": ["locating fixture"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for JGA4.", {"ids": JGA4_PARTS}),
    ("product_parts", "What components go into an ALK7?", {"ids": ALK7_PARTS}),
    ("product_parts", "bill of materials for the heavy-duty joystick gaiter?", {"ids": JGB2_PARTS}),
    ("product_parts", "Which part numbers get consumed when we build ALF3?", {"ids": ALF3_PARTS}),
    # before_after
    ("before_after", "Before the retaining plate gets screwed down on JGA4, what has to be finished?",
     {"all": ["Fit bellows boot", "Insert clamp ring"], "none": ["Fit joystick knob", "Leak test"]}),
    ("before_after", "On JGA4, which step follows directly on from inserting the clamp ring?",
     {"all": ["Screw retaining plate"], "none": ["Press shaft seal", "Fit bellows boot"]}),
    ("before_after", "Which ALK7 operations have to be done before op 50?",
     {"all": ["Fit compression spring", "Press pivot pin"], "none": ["Apply warning label", "Function test"]}),
    ("before_after", "Does pressing the pivot pin on ALK7 have to wait for the latch bolt to go in?", {"yes": False}),
    ("before_after", "ALF3: what comes directly after the latch bolt is inserted?",
     {"all": ["Fit torsion spring"], "none": ["Insert detent balls", "Load lock housing"]}),
    ("before_after", "For the ALF3 flip test, which steps have to be complete beforehand, all the way back?",
     {"all": ["Load lock housing", "Insert latch bolt", "Insert detent balls", "Fit torsion spring",
              "Screw lock cover"]}),
    ("before_after", "JGB2 - what's done right after the hose clamp is crimped?",
     {"all": ["Screw retaining plate"], "none": ["Press double-lip seal", "Fit bellows boot"]}),
    # times
    ("times", "How long is step 5 on JGA4?", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What's the total work content of JGA4 in seconds?", {"pattern": r"\b365\b"}),
    ("times", "How much time do I budget for the JGA4 leak check?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "cycle time of ALK7 op 70?", {"pattern": r"\b45\b"}),
    ("times", "If I add up all the ALK7 operations, how long is that?", {"pattern": r"\b200\b"}),
    ("times", "How long does dropping the detent balls in take on ALF3?", {"pattern": r"\b25\b"}),
    ("times", "What's the whole ALF3 lock going to take, summed over all steps?", {"pattern": r"\b255\b"}),
    # counts
    ("counts", "How many steps are in the JGA4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does ALF3 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on ALK7?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers go into JGA4?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps for the heavy-duty gaiter?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are on the ALK7 parts list?", {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Which products need the torque driver?", {"pattern": both("JGA4", "ALK7", "JGB2", "ALF3")}),
    ("products_using", "Which products is the seal press used on?",
     {"pattern": both("JGA4", "JGB2"), "none": ["ALK7", "ALF3"]}),
    ("products_using", "which assemblies call for a spring hook?",
     {"pattern": both("ALK7", "ALF3"), "none": ["JGA4", "JGB2"]}),
    ("products_using", "What products are the M3 screws p17125 fitted in?",
     {"pattern": both("JGA4", "ALK7", "JGB2", "ALF3")}),
    ("products_using", "The bellows boot p17122 - which products use it?",
     {"pattern": both("JGA4", "JGB2"), "none": ["ALK7", "ALF3"]}),
    ("products_using", "Is the lock cover p17132 used on more than one product? Which ones?",
     {"pattern": both("ALK7", "ALF3"), "none": ["JGA4", "JGB2"]}),
    # loose_step
    ("loose_step", "On JGA4, which step is the bit where the knob gets pushed onto the stick?",
     {"all": ["Fit joystick knob"]}),
    ("loose_step", "What tool do they use on JGB2 where the seal goes into the flange bore?", {"all": ["seal press"]}),
    ("loose_step", "ALK7: what parts are used when the lever gets pinned into the housing?",
     {"ids": ["p17130", "p17131"]}),
    ("loose_step", "On ALF3, what puts the little balls into the side holes?", {"all": ["ball feeder"]}),
    ("loose_step", "JGA4: how long does pulling the boot over the shaft take?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("loose_step", "In the JGB2 instruction, which step is where they check the boot doesn't kink?",
     {"all": ["Check boot alignment"]}),
    # part_ref
    ("part_ref", "What is p17136 for?", {"all": ["hose clamp"]}),
    ("part_ref", "How many of p17125 go into one JGA4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "qty of p17138 per ALF3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p17131 - what's that part?", {"all": ["pivot pin"]}),
    ("part_ref", "Which operation uses p17133?", {"all": ["Apply warning label"]}),
    # refuse
    ("refuse", "How long does the JGB2 leak test take?", {"refuse": True}),
    ("refuse", "What's the total cycle time for the heavy-duty gaiter JGB2?", {"refuse": True}),
    ("refuse", "What torque are the ALK7 cover screws tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the bellows boot?", {"refuse": True}),
    ("refuse", "What's the pass limit on the release force in the ALK7 function test?", {"refuse": True}),
    ("refuse", "Which test fluid is sprayed on in the JGA4 leak test?", {"refuse": True}),
    ("refuse", "What does one flip-up armrest lock cost to make?", {"refuse": True}),
    ("refuse", "What is the first step for the armrest lock WCL9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")
