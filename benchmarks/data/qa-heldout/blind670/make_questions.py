"""Write questions.jsonl of the blind670 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern every one of the product IDs must match, whole-word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


CSP6_TOOLS = ["swivel fixture", "grease gun", "ball magnet", "arbor press", "torque wrench", "socket wrench",
              "swivel test stand"]
BPL4_TOOLS = ["lever fixture", "arbor press", "rubber mallet", "spring hook", "torque wrench", "grease gun",
              "pedal test rig"]
TPL8_TOOLS = ["lever fixture", "arbor press", "rubber mallet", "circlip pliers", "spring hook", "pedal test rig"]
KSP2_TOOLS = ["swivel fixture", "grease gun", "ball magnet", "roller forming head", "seal driver", "swivel test stand"]

Q = [
    # first_last
    ("first_last", "whats the first thing you do on csp6", {"all": ["Clamp top plate"]}),
    ("first_last", "last op on the bpl4 pedal lever?", {"all": ["Pedal force test"]}),
    ("first_last", "tpl8 where do i start", {"all": ["Clamp lever arm"]}),
    ("first_last", "ksp2 what is the very last step before it ships", {"all": ["Swivel test"]}),
    ("first_last", "which op opens the bpl4 routing", {"all": ["Load lever arm"]}),
    ("first_last", "how does tpl8 finish, wich step is last", {"all": ["Check lever travel"]}),
    # product_tools
    ("product_tools", "what tools do i need for csp6", {"all": CSP6_TOOLS}),
    ("product_tools", "list every tool for the tractor pedal lever tpl8", {"all": TPL8_TOOLS}),
    ("product_tools", "tools to have on the bench for ksp2", {"all": KSP2_TOOLS}),
    ("product_tools", "forklift brake pedal lever - what tooling does the whole job take", {"all": BPL4_TOOLS}),
    ("product_tools", "which tool gets used in two diferent steps on csp6",
     {"all": ["swivel fixture"], "none": ["socket wrench", "torque wrench"]}),
    # product_parts
    ("product_parts", "parts list for csp6 pls",
     {"ids": ["p16520", "p16521", "p16522", "p16523", "p16524", "p16525", "p16526"]}),
    ("product_parts", "what parts go into a bpl4",
     {"ids": ["p16530", "p16531", "p16532", "p16533", "p16534", "p16535", "p16524"]}),
    ("product_parts", "tpl8 which part numbers do i need to pull from stores",
     {"ids": ["p16536", "p16531", "p16537", "p16538", "p16533", "p16534"]}),
    ("product_parts", "the kingpinless plate ksp2, what parts does it take",
     {"ids": ["p16528", "p16522", "p16529", "p16526"]}),
    # before_after
    ("before_after", "csp6 everything that has to be finished before tightening the king bolt",
     {"all": ["Lay swivel section", "Place steel balls", "Press dust seal", "Grease upper raceway", "Clamp top plate"],
      "none": ["Fit grease nipple", "Swivel test"]}),
    ("before_after", "on csp6 which steps feed directly into laying the swivel section",
     {"all": ["Place steel balls", "Press dust seal"], "none": ["Fit grease nipple", "Tighten king bolt", "Swivel test"]}),
    ("before_after", "what can i start on csp6 straight after the top plate is clamped",
     {"all": ["Grease upper raceway", "Press dust seal", "Fit grease nipple"],
      "none": ["Swivel test", "Tighten king bolt"]}),
    ("before_after", "bpl4 what must be done before setting the stop bolt",
     {"all": ["Fit pedal pad"],
      "none": ["Press pivot bushings", "Insert pivot pin", "Mount return spring", "Lubricate pivot"]}),
    ("before_after", "all the ops that come ahead of lubricating the pivot on bpl4",
     {"all": ["Load lever arm", "Press pivot bushings", "Insert pivot pin", "Mount return spring"],
      "none": ["Fit pedal pad", "Set stop bolt", "Pedal force test"]}),
    ("before_after", "on ksp2 do the balls have to be in before you press the dust seal", {"yes": False}),
    ("before_after", "whats the next step after fitting the circlip on tpl8",
     {"all": ["Attach pedal pad"], "none": ["Insert pivot shaft", "Check lever travel"]}),
    # times
    ("times", "how long is step 3 on csp6", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "total assembly time csp6", {"pattern": r"\b415\b"}),
    ("times", "how many seconds for the pedal force test on bpl4", {"pattern": r"\b55\b"}),
    ("times", "bpl4 whole thing start to end how long", {"pattern": r"\b240\b|\b4 ?min"}),
    ("times", "ksp2 time for rolling the lip over", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "total work content for ksp2", {"pattern": r"\b420\b|\b7 ?min"}),
    ("times", "step 5 csp6 how long does it take", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "how many steps in csp6", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of operations on tpl8?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many tools does ksp2 use", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers are in bpl4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many steel balls go in a ksp2", {"pattern": r"\b32\b"}),
    ("counts", "csp6 how many tools total", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which products use the arbor press",
     {"pattern": prods("csp6", "bpl4", "tpl8"), "none": ["ksp2"]}),
    ("products_using", "where is the grease gun used", {"pattern": prods("csp6", "bpl4", "ksp2"), "none": ["tpl8"]}),
    ("products_using", "what gets built with the spring hook", {"pattern": prods("bpl4", "tpl8"), "none": ["csp6", "ksp2"]}),
    ("products_using", "which products take the p16522 steel balls",
     {"pattern": prods("csp6", "ksp2"), "none": ["bpl4", "tpl8"]}),
    ("products_using", "lock nut p16524 goes into which assemblies",
     {"pattern": prods("csp6", "bpl4"), "none": ["ksp2", "tpl8"]}),
    ("products_using", "the pedal pad, which levers is that on",
     {"pattern": prods("bpl4", "tpl8"), "none": ["csp6", "ksp2"]}),
    # loose_step
    ("loose_step", "csp6 the part where you put the balls in the groove - what tool is that", {"all": ["ball magnet"]}),
    ("loose_step", "on bpl4 when do you grease the pivot, which op number", {"pattern": r"\b70\b|\bstep 7\b"}),
    ("loose_step", "ksp2 the step where the edge gets rolled over the ring, what tool", {"all": ["roller forming head"]}),
    ("loose_step", "tpl8 the step where the clip goes on the end of the shaft, which tool do i use",
     {"all": ["circlip pliers"]}),
    ("loose_step", "csp6 the bit where the big bolt thru the middle gets torqued, how long",
     {"pattern": r"\b75\b|\b1\.25 ?min"}),
    ("loose_step", "bpl4 once the rubber is on the pedal, what step follows",
     {"all": ["Set stop bolt"], "none": ["Insert pivot pin", "Mount return spring"]}),
    # part_ref
    ("part_ref", "what is p16525", {"all": ["grease nipple"]}),
    ("part_ref", "how many of p16531 on a bpl4", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p16529 whats that for", {"all": ["swivel ring"]}),
    ("part_ref", "which step uses p16537", {"all": ["Insert pivot shaft"]}),
    ("part_ref", "how many p16522 in csp6", {"pattern": r"\b24\b"}),
    # refuse
    ("refuse", "how long does tpl8 take start to finish", {"refuse": True}),
    ("refuse", "what torque do i set for the stop bolt on bpl4", {"refuse": True}),
    ("refuse", "which nlgi grade grease goes in csp6", {"refuse": True}),
    ("refuse", "who supplies the pedal pads", {"refuse": True}),
    ("refuse", "whats the max load rating of the ksp2 plate", {"refuse": True}),
    ("refuse", "how many stations is the tpl8 line split over", {"refuse": True}),
    ("refuse", "what material is the bpl4 lever arm", {"refuse": True}),
    ("refuse", "tightening torque for the grease nipple on csp6?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")


if __name__ == "__main__":
    main()
