"""Write questions.jsonl of the blind664 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


AIH5_PARTS = ["p16420", "p16421", "p16422", "p16423", "p16424", "p16425", "p16426", "p16427"]
HCB7_PARTS = ["p16430", "p16431", "p16432", "p16433", "p16434", "p16435", "p16427"]
CIH3_PARTS = ["p16436", "p16421", "p16437", "p16422", "p16424", "p16438", "p16427"]
SHC4_PARTS = ["p16439", "p16431", "p16428", "p16429"]

Q = [
    # first_last
    ("first_last", "Name the operation an operator starts with on the filter impeller housing AIH5.",
     {"all": ["Load housing shell"]}),
    ("first_last", "What's the very last thing done on AIH5 before it leaves the bench?",
     {"all": ["Spin test"], "none": ["Screw inlet flange"]}),
    ("first_last", "State the first step of the heater clamp bracket HCB7 routing.",
     {"all": ["Load bracket body"]}),
    ("first_last", "HCB7 is finished with which operation?",
     {"all": ["Grip test"], "none": ["Apply warning label"]}),
    ("first_last", "On the canister impeller housing CIH3, the final operation is ____.",
     {"all": ["Leak test"]}),
    ("first_last", "Which job opens the SHC4 suction heater clamp assembly?",
     {"all": ["Place clamp frame"]}),
    # product_tools
    ("product_tools", "List every tool a new operator has to have at hand to build AIH5.",
     {"all": ["housing nest", "arbor press", "rubber-tipped pliers", "seal press", "impeller gauge",
              "snap fixture", "torque driver", "spin test rig"]}),
    ("product_tools", "Which tools does the HCB7 bracket routing call for, from start to finish?",
     {"all": ["bracket fixture", "arbor press", "liner roller", "spring pliers", "torque driver",
              "label applicator", "push-pull gauge"]}),
    ("product_tools", "Name all the tools used in the CIH3 assembly instruction.",
     {"all": ["housing nest", "arbor press", "O-ring cone", "impeller gauge", "torque driver", "leak tester"]}),
    ("product_tools", "what tools do i need for the SHC4 clamp",
     {"all": ["bracket fixture", "arbor press", "hex key", "pad pliers", "push-pull gauge"]}),
    ("product_tools", "For the leak test on CIH3, which piece of equipment is used?",
     {"all": ["leak tester"]}),
    # product_parts
    ("product_parts", "List the part numbers that go into one AIH5 impeller housing.", {"ids": AIH5_PARTS}),
    ("product_parts", "Give me the full parts list for HCB7, with part numbers.", {"ids": HCB7_PARTS}),
    ("product_parts", "Which parts (by number) are needed to assemble the canister impeller housing CIH3?",
     {"ids": CIH3_PARTS}),
    ("product_parts", "What parts make up an SHC4? Quote the part numbers.", {"ids": SHC4_PARTS}),
    # before_after
    ("before_after", "On AIH5, which operations have to be finished right before the housing cover can be snapped on?",
     {"all": ["Seat shaft seal", "Mount impeller rotor"], "none": ["Screw inlet flange", "Spin test"]}),
    ("before_after", "Everything that must already be done on AIH5 before the impeller rotor is mounted: list it.",
     {"all": ["Load housing shell", "Press shaft bushing", "Insert ceramic shaft"],
      "none": ["Seat shaft seal", "Snap housing cover", "Spin test"]}),
    ("before_after", "Can the shaft seal on AIH5 be seated before the ceramic shaft has gone in?", {"yes": True}),
    ("before_after", "Once the bracket body of HCB7 is loaded, which operations can follow directly?",
     {"all": ["Insert suction cups", "Press clamp spring"], "none": ["Fit rubber liner", "Screw clamp jaw"]}),
    ("before_after", "State the operations on HCB7 that op 50 waits for directly.",
     {"all": ["Fit rubber liner", "Press clamp spring"], "none": ["Apply warning label", "Grip test"]}),
    ("before_after", "In CIH3, what comes next after the shaft bushing is pressed in?",
     {"all": ["Mount impeller"], "none": ["Fit volute O-ring", "Leak test"]}),
    ("before_after", "Before the volute cover of CIH3 can be closed, which steps all have to be complete?",
     {"all": ["Load volute housing", "Press shaft bushing", "Fit volute O-ring", "Mount impeller"],
      "none": ["Leak test"]}),
    ("before_after", "On SHC4, what does the operator do straight after turning in the thumb screw?",
     {"all": ["Fit pressure pad"], "none": ["Pull test", "Press suction cups"]}),
    # times
    ("times", "How many seconds are allowed for step 7 of AIH5?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "How long does it take to seat the seal into the shell groove on AIH5?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "State the total work content of AIH5 in seconds.", {"pattern": r"\b430\b"}),
    ("times", "What's the time for op 20 on the HCB7 bracket?", {"pattern": r"\b35\b"}),
    ("times", "How long is the grip test on HCB7?", {"pattern": r"\b45\b"}),
    ("times", "Add up all the HCB7 operation times: what is the total?", {"pattern": r"\b215\b"}),
    ("times", "One SHC4 clamp takes how long to assemble in total?", {"pattern": r"\b162\b"}),
    # counts
    ("counts", "How many steps are there in the AIH5 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "CIH3 is built in how many operations?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many self-tapping screws go into one CIH3?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "State the number of different tools needed for HCB7.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers does the SHC4 clamp use?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many suction cups are pushed into the HCB7 bracket?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products need the arbor press?",
     {"pattern": products("AIH5", "HCB7", "CIH3", "SHC4")}),
    ("products_using", "Name the products on which the torque driver is used.",
     {"pattern": products("AIH5", "HCB7", "CIH3"), "none": ["SHC4"]}),
    ("products_using", "The push-pull gauge is needed for which products?",
     {"pattern": products("HCB7", "SHC4"), "none": ["AIH5", "CIH3"]}),
    ("products_using", "List the products that use part p16427.",
     {"pattern": products("AIH5", "HCB7", "CIH3"), "none": ["SHC4"]}),
    ("products_using", "Suction cups are fitted on which of our products?",
     {"pattern": products("HCB7", "SHC4"), "none": ["AIH5", "CIH3"]}),
    ("products_using", "Which assemblies start in the housing nest?",
     {"pattern": products("AIH5", "CIH3"), "none": ["HCB7", "SHC4"]}),
    # loose_step
    ("loose_step", "On AIH5, what tool is used for the bit where the rubber seal gets pressed into the groove?",
     {"all": ["seal press"]}),
    ("loose_step", "Which step number on AIH5 is the one where the cover clicks onto the shell?",
     {"pattern": r"\b6\b"}),
    ("loose_step", "What do you use on HCB7 to put the unplug-before-service sticker on?",
     {"all": ["label applicator"]}),
    ("loose_step", "For HCB7, name the tool for flattening the rubber into the jaw seat.",
     {"all": ["liner roller"]}),
    ("loose_step", "When the O-ring is rolled onto the volute rim of CIH3, which tool does the operator use?",
     {"all": ["O-ring cone"]}),
    ("loose_step", "How long is allowed on SHC4 for pushing the pad onto the end of the thumb screw?",
     {"pattern": r"\b20\b"}),
    # part_ref
    ("part_ref", "What is part p16423 used for?", {"all": ["shaft seal"]}),
    ("part_ref", "How many of p16427 does one CIH3 take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which operation is p16433 fitted?", {"all": ["Press clamp spring"]}),
    ("part_ref", "What is p16428?", {"all": ["thumb screw"]}),
    ("part_ref", "At which step of CIH3 does p16422 go in?", {"all": ["Mount impeller"]}),
    # refuse
    ("refuse", "How long does the leak test on CIH3 take?", {"refuse": True}),
    ("refuse", "What is the total assembly time of one CIH3 housing?", {"refuse": True}),
    ("refuse", "What torque should the driver be set to for the HCB7 jaw screws?", {"refuse": True}),
    ("refuse", "Who supplies the ceramic bushing?", {"refuse": True}),
    ("refuse", "What colour is the AIH5 housing cover?", {"refuse": True}),
    ("refuse", "Which air pressure is used for the CIH3 leak test?", {"refuse": True}),
    ("refuse", "How many AIH5 housings are built per shift?", {"refuse": True}),
    ("refuse", "What minimum holding force must an SHC4 reach in the pull test?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
