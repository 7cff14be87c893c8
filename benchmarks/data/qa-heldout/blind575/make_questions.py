"""Write questions.jsonl of the blind575 held-out set (run from this folder): 60 questions, expectations
from the committed documents as `kb show <ID> --json` prints them (times in seconds as stored)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids_and_kinds: tuple[str, str]) -> str:
    """A pattern that every product is named (by its ID, or by its kind), whole words, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b({i}|{k})\b)" for i, k in ids_and_kinds)


SKA = ("SKA31", "side kickstand")
DHB = ("DHB52", "deck hinge")
CKT = ("CKT17", "centre kickstand")
KMP = ("KMP46", "kickstand mounting plate")

SKA_TOOLS = ["bracket fixture", "arbor press", "torque driver", "grease gun", "alignment pin", "torque wrench",
             "spring hook", "sensor tester"]
DHB_TOOLS = ["hinge fixture", "arbor press", "grease gun", "torque driver", "alignment pin", "circlip pliers",
             "torque wrench", "hinge cycle rig"]
CKT_TOOLS = ["stand fixture", "arbor press", "rubber mallet", "grease gun", "alignment pin", "spring hook",
             "travel gauge"]
KMP_TOOLS = ["plate fixture", "alignment pin", "hex key", "torque wrench", "paint marker", "try square"]

Q = [
    # first_last
    ("first_last", "Which operation opens the assembly sequence of the side kickstand SKA31?",
     {"all": ["Clamp mounting bracket"]}),
    ("first_last", "Please state the final operation recorded in the routing for deck hinge DHB52.",
     {"all": ["Cycle test"]}),
    ("first_last", "Is it correct that work on the centre kickstand CKT17 begins by clamping the stand frame?",
     {"yes": True}),
    ("first_last", "With which operation does the KMP46 instruction conclude?",
     {"all": ["Inspect squareness"]}),
    ("first_last", "For the record, what is the concluding step on CKT17?",
     {"all": ["Check stand travel"]}),
    ("first_last", "Can you confirm that pressing the hinge bushings is the very first operation on DHB52?",
     {"yes": False}),
    # product_tools
    ("product_tools", "List every tool required to assemble the side kickstand SKA31.", {"all": SKA_TOOLS}),
    ("product_tools", "Which tools does the DHB52 deck hinge routing call for, across all of its operations?",
     {"all": DHB_TOOLS}),
    ("product_tools", "Enumerate the complete tooling an operator needs for the centre kickstand.", {"all": CKT_TOOLS}),
    ("product_tools", "What equipment must be available at the station to build KMP46?", {"all": KMP_TOOLS}),
    ("product_tools", "Is it correct that a rubber mallet is among the tools used on SKA31?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers are consumed in building SKA31?",
     {"ids": ["p14920", "p14921", "p14922", "p14923", "p14924", "p14925", "p14926", "p14927", "p14928"]}),
    ("product_parts", "Provide the complete parts list of the deck hinge DHB52, with part numbers.",
     {"ids": ["p14922", "p14926", "p14929", "p14930", "p14931", "p14932", "p14933", "p14934", "p14935", "p14936"]}),
    ("product_parts", "What components go into the centre kickstand?",
     {"ids": ["p14921", "p14922", "p14924", "p14928", "p14937", "p14938"]}),
    ("product_parts", "Itemise the parts of the kickstand mounting plate KMP46 by number.",
     {"ids": ["p14920", "p14927", "p14936", "p14939"]}),
    # before_after
    ("before_after", "On SKA31, which operations immediately precede hooking the return spring?",
     {"all": ["Mount position sensor", "Tighten pivot nut"], "none": ["Insert kickstand leg", "Grease pivot bore"]}),
    ("before_after", "Before the hinge shaft can be secured on DHB52, which operations must already be complete, "
     "whether directly or indirectly?",
     {"all": ["Fit stop block", "Join upper plate", "Grease knuckles", "Press hinge bushings", "Clamp lower plate"],
      "none": ["Mount latch hook", "Cycle test"]}),
    ("before_after", "On CKT17, what is the next operation directly after the pivot has been greased?",
     {"all": ["Mount frame on deck bracket"], "none": ["Hook twin springs", "Check stand travel"]}),
    ("before_after", "Is it correct that the SKA31 function check may only be carried out once the position sensor "
     "has been mounted?", {"yes": True}),
    ("before_after", "Which DHB52 operations depend, directly or through others, on op 40?",
     {"all": ["Secure hinge shaft", "Mount latch hook", "Cycle test"],
      "none": ["Join upper plate", "Grease knuckles", "Press hinge bushings"]}),
    ("before_after", "For KMP46, what is done straight after the bolts have been pushed through?",
     {"all": ["Tighten lock nuts"], "none": ["Mark nuts", "Inspect squareness"]}),
    ("before_after", "Does fitting the foot pads on the centre kickstand have to wait until the pivot bushings are "
     "pressed in?", {"yes": False}),
    # times
    ("times", "What is the standard time allowed for step 7 of SKA31?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "State the total assembly time of the side kickstand SKA31.", {"pattern": r"\b430\b"}),
    ("times", "How long should joining the upper plate take on the deck hinge?", {"pattern": r"\b55\b"}),
    ("times", "What is the summed work content for DHB52 over all operations?", {"pattern": r"\b355\b"}),
    ("times", "Is it correct that tightening the lock nuts on KMP46 is timed at 90 seconds?", {"yes": True}),
    ("times", "How much time is allotted to checking the bracket for squareness on KMP46?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "If the step times of KMP46 are added up, what total results?", {"pattern": r"\b240\b|\b4 min"}),
    # counts
    ("counts", "How many operations make up the SKA31 routing?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Is it correct that the centre kickstand CKT17 comprises seven steps?", {"yes": True}),
    ("counts", "How many distinct tools does the deck hinge DHB52 require?", {"pattern": r"\b(8|eight)\b"}),
    ("counts", "How many different parts are listed for KMP46?", {"pattern": r"\b(4|four)\b"}),
    ("counts", "What quantity of return springs is fitted on CKT17?", {"pattern": r"\b(2|two)\b"}),
    ("counts", "Please confirm that DHB52 consists of nine operations.", {"yes": False}),
    # products_using
    ("products_using", "Which products call for the arbor press?",
     {"pattern": products(SKA, DHB, CKT), "none": ["KMP46"]}),
    ("products_using", "In which products' processes is the torque wrench used?",
     {"pattern": products(SKA, DHB, KMP), "none": ["CKT17"]}),
    ("products_using", "Which products consume part p14922?",
     {"pattern": products(SKA, DHB, CKT), "none": ["KMP46"]}),
    ("products_using", "Name every product whose documents list the M6 bolt p14936.",
     {"pattern": products(DHB, KMP), "none": ["SKA31", "CKT17"]}),
    ("products_using", "Where is a spring hook needed? Please name the products.",
     {"pattern": products(SKA, CKT), "none": ["DHB52", "KMP46"]}),
    ("products_using", "Which assemblies make use of the alignment pin?", {"pattern": products(SKA, DHB, CKT, KMP)}),
    # loose_step
    ("loose_step", "On SKA31, what is the name of the step where the leg is swung through both end stops?",
     {"all": ["Function check"]}),
    ("loose_step", "At the stage on DHB52 where the circlip is snapped into the shaft groove, which part is fitted?",
     {"ids": ["p14934"]}),
    ("loose_step", "What time is allowed on SKA31 for screwing the sensor onto the bracket?", {"pattern": r"\b50\b"}),
    ("loose_step", "When the rubber pads are pushed onto the feet of the centre kickstand, which tool is used?",
     {"all": ["rubber mallet"]}),
    ("loose_step", "What is the KMP46 operation called in which the nuts receive a stripe of torque seal?",
     {"all": ["Mark nuts"]}),
    ("loose_step", "During the DHB52 check where the hinge is folded and unfolded twenty times, which equipment is used?",
     {"all": ["cycle rig"]}),
    # part_ref
    ("part_ref", "What is part p14933 used for?", {"all": ["hinge shaft"]}),
    ("part_ref", "How many of p14930 are required per deck hinge?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "How many pieces of p14928 does the centre kickstand CKT17 take?", {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "In which step of SKA31 is p14925 installed?", {"all": ["Mount position sensor"]}),
    ("part_ref", "Is it correct that KMP46 requires two of part p14927?", {"yes": True}),
    # refuse
    ("refuse", "What is the cycle time of the centre kickstand CKT17?", {"refuse": True}),
    ("refuse", "What tightening torque is specified for the screws that hold the position sensor on SKA31?",
     {"refuse": True}),
    ("refuse", "Who approved the SKA31 routing for release?", {"refuse": True}),
    ("refuse", "What does the finished deck hinge DHB52 weigh?", {"refuse": True}),
    ("refuse", "How long does pressing the pivot bushings take on CKT17?", {"refuse": True}),
    ("refuse", "Which steel grade is the kickstand leg made from?", {"refuse": True}),
    ("refuse", "Which supplier delivers the rubber foot pads for the centre kickstand?", {"refuse": True}),
    ("refuse", "What is the maximum load rating of the kickstand mounting plate KMP46?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for category, question, expect in Q:
            f.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")
    print(len(Q), "questions")
