"""Write questions.jsonl of the blind490 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


PPL4_TOOLS = ["shaft fixture", "grease dispenser", "seal cone", "spring guide", "arbor press", "button wrench",
              "stroke tester"]
MCP6_TOOLS = ["block fixture", "grease dispenser", "piston tweezers", "seal cone", "spring guide", "arbor press",
              "torque screwdriver", "travel gauge"]
TEJ8_TOOLS = ["frame nest", "bar pusher", "spring guide", "pin press", "torque screwdriver", "snap fixture",
              "force gauge"]

Q = [
    # first_last
    ("first_last", "Which operation opens the PPL4 routing?", {"all": ["Clamp plunger shaft"]}),
    ("first_last", "What is the last operation carried out on the TEJ8 tip ejector?", {"all": ["Ejection force test"]}),
    ("first_last", "For the MCP6 plunger block, what do you do first?", {"all": ["Mount plunger block"]}),
    ("first_last", "Which step closes out the ETE3 build?", {"all": ["Cycle test"]}),
    ("first_last", "Audit check: is loading the ejector frame the opening operation on TEJ8?", {"yes": True}),
    ("first_last", "Does the MCP6 instruction finish with screwing down the top plate?", {"yes": False}),
    # product_tools
    ("product_tools", "List every tool needed to assemble PPL4.", {"all": PPL4_TOOLS}),
    ("product_tools", "Which tools does the MCP6 work instruction call for, all of them please?", {"all": MCP6_TOOLS}),
    ("product_tools", "What equipment is used across the whole TEJ8 routing?", {"all": TEJ8_TOOLS}),
    ("product_tools", "Is a soldering iron among the tools for the ETE3 ejector?", {"yes": True}),
    ("product_tools", "Does any TEJ8 operation need the arbor press?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me all the part numbers that go into PPL4.",
     {"ids": ["p13520", "p13521", "p13522", "p13523", "p13524", "p13525"]}),
    ("product_parts", "Which parts are consumed building one MCP6 block?",
     {"ids": ["p13526", "p13521", "p13527", "p13522", "p13523", "p13529", "p13530"]}),
    ("product_parts", "Complete parts list for TEJ8, with part numbers.",
     {"ids": ["p13530", "p13531", "p13532", "p13533", "p13534", "p13535", "p13536", "p13537"]}),
    ("product_parts", "what parts does the ETE3 motorised ejector need",
     {"ids": ["p13538", "p13539", "p13532", "p13533", "p13530"]}),
    # before_after
    ("before_after", "On PPL4, what has to be finished immediately before the stop collar is pressed on?",
     {"all": ["Fit piston seal", "Slide return spring"], "none": ["Screw on push button", "Stroke test"]}),
    ("before_after", "PPL4: must the piston be greased before the push button is screwed on?", {"yes": True}),
    ("before_after", "Is the return spring required to be fitted before the piston seal on PPL4?", {"yes": False}),
    ("before_after", "Which MCP6 steps feed directly into pressing the top plate?",
     {"all": ["Fit piston seals", "Insert return springs"], "none": ["Screw top plate", "Check piston travel"]}),
    ("before_after", "Once the ejector button is mounted on TEJ8, what are the next operations?",
     {"all": ["Fit ejector cover", "Clip release lever"],
      "none": ["Load ejector frame", "Insert ejector bar", "Fit ejector springs"]}),
    ("before_after", "In ETE3, which step comes right before the housing is closed?",
     {"all": ["Set ejector springs"], "none": ["Cycle test"]}),
    ("before_after", "Does op 20 on TEJ8 have to be complete before the ejection force test can start?", {"yes": True}),
    # times
    ("times", "What is the time for step 5 of PPL4?", {"pattern": r"\b60\b|\b1(\.0)?\s*min"}),
    ("times", "Total assembly time for one PPL4 plunger?", {"pattern": r"\b335\b"}),
    ("times", "How long is op 40 on the TEJ8 routing?", {"pattern": r"\b50(\.0)?\s*(s\b|sec)"}),
    ("times", "Sum of the standard times on TEJ8, please.", {"pattern": r"\b290\b"}),
    ("times", "How much time is allowed for soldering the motor wires on ETE3?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "What does a complete ETE3 take in total, time-wise?", {"pattern": r"\b525\b|\b8\.75\b"}),
    ("times", "Verify: is closing the ETE3 housing rated at 90 seconds?", {"yes": True}),
    # counts
    ("counts", "How many steps are in the PPL4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations in the MCP6 instruction?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Count the distinct tools used on TEJ8.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does ETE3 use?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M2 screws get driven in on ETE3?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "Does TEJ8 have exactly eight distinct parts?", {"yes": True}),
    # products_using
    ("products_using", "Which products use the spring guide?", {"pattern": prods("PPL4", "MCP6", "TEJ8", "ETE3")}),
    ("products_using", "On which products is the torque screwdriver used?",
     {"pattern": prods("MCP6", "TEJ8", "ETE3"), "none": ["PPL4"]}),
    ("products_using", "Which assemblies need the arbor press?",
     {"pattern": prods("PPL4", "MCP6"), "none": ["TEJ8", "ETE3"]}),
    ("products_using", "Which products contain part p13530?",
     {"pattern": prods("MCP6", "TEJ8", "ETE3"), "none": ["PPL4"]}),
    ("products_using", "Where is the piston seal p13522 fitted - which products?",
     {"pattern": prods("PPL4", "MCP6"), "none": ["TEJ8", "ETE3"]}),
    ("products_using", "Is the bar pusher used on any product apart from TEJ8?",
     {"yes": True, "pattern": r"\bETE3\b"}),
    # loose_step
    ("loose_step", "Which PPL4 step is the bit where the seal is rolled into the groove?", {"all": ["Fit piston seal"]}),
    ("loose_step", "On MCP6, what tool is used when the springs are dropped into their pockets?",
     {"all": ["spring guide"]}),
    ("loose_step", "For TEJ8, how long does it take to snap the lever on?", {"pattern": r"\b20(\.0)?\s*(s\b|sec)"}),
    ("loose_step", "ETE3: which part goes in when the motor is pushed into the housing?", {"ids": ["p13539"]}),
    ("loose_step", "TEJ8, where the cover goes on - which parts are fitted there?", {"ids": ["p13536", "p13530"]}),
    ("loose_step", "MCP6: what comes directly before the piston travel gets measured?",
     {"all": ["Screw top plate"], "none": ["Press top plate"]}),
    # part_ref
    ("part_ref", "What is p13524 used for?", {"all": ["stop collar"]}),
    ("part_ref", "How many of part p13527 are needed per MCP6?", {"pattern": r"\b8\b|\beight\b"}),
    ("part_ref", "Which step installs p13535?", {"all": ["Mount ejector button"]}),
    ("part_ref", "how many p13530 go into one MCP6", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What is part p13538?", {"all": ["motor housing"]}),
    # refuse
    ("refuse", "What is the total assembly time for MCP6?", {"refuse": True}),
    ("refuse", "How long does inserting the pistons take on MCP6?", {"refuse": True}),
    ("refuse", "Which supplier provides the piston seals?", {"refuse": True}),
    ("refuse", "What torque setting is specified for the TEJ8 cover screws?", {"refuse": True}),
    ("refuse", "What minimum ejection force must a TEJ8 reach to pass its test?", {"refuse": True}),
    ("refuse", "Who approved revision B of the PPL4 routing?", {"refuse": True}),
    ("refuse", "What does the drive motor of ETE3 cost per unit?", {"refuse": True}),
    ("refuse", "How many ETE3 ejectors are built per shift?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
