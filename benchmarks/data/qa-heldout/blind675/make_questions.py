"""Write questions.jsonl of the blind675 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(present, absent=()):
    """A whole-word pattern that needs every product in `present`; `absent` ones go to `none`."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in present)
    exp = {"pattern": pat}
    if absent:
        exp["none"] = list(absent)
    return exp


FKN9_TOOLS = ["knob fixture", "grease syringe", "washer tweezers", "spring tweezers", "circlip pliers",
              "drag torque tester"]
BSC27_TOOLS = ["cartridge nest", "spring winding mandrel", "spring hook", "arbor press", "spring tweezers",
               "grease syringe", "torque driver", "bail trip gauge"]
RDQ5_TOOLS = ["knob fixture", "spring tweezers", "washer tweezers", "hex key", "torque driver", "drag torque tester"]
BRS14_TOOLS = ["bail fixture", "spring winding mandrel", "arbor press", "spring hook", "torque driver",
               "bail trip gauge"]

Q = [
    # first_last
    ("first_last", "Which operation opens the FKN9 routing?", {"all": ["Load knob shell"]}),
    ("first_last", "What is the final operation on the bail spring cartridge BSC27?", {"all": ["Snap test"]}),
    ("first_last", "With which step does the RDQ5 work instruction begin?", {"all": ["Mount rear knob body"]}),
    ("first_last", "What is the last thing done to the rear drag knob before it leaves the station?",
     {"all": ["Click and torque test"]}),
    ("first_last", "First operation for BRS14, please.", {"all": ["Load bail arm"]}),
    ("first_last", "How does the BRS14 bail arm spring process finish - which operation comes last?",
     {"all": ["Trip test"]}),
    # product_tools
    ("product_tools", "List every tool needed to build the front drag knob FKN9.", {"all": FKN9_TOOLS}),
    ("product_tools", "Which tools and fixtures does the BSC27 routing sheet call for?", {"all": BSC27_TOOLS}),
    ("product_tools", "What equipment do I have to set out at the station for the RDQ5 rear drag knob?",
     {"all": RDQ5_TOOLS}),
    ("product_tools", "Give me the complete tool list for BRS14.", {"all": BRS14_TOOLS}),
    ("product_tools", "Is a torque driver used anywhere in the FKN9 assembly?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers make up the front drag knob FKN9?",
     {"ids": [f"p166{n:02d}" for n in range(0, 8)]}),
    ("product_parts", "Please list all parts consumed on the BSC27 bail spring cartridge.",
     {"ids": ["p16602", "p16608", "p16609", "p16610", "p16611", "p16612", "p16613", "p16614"]}),
    ("product_parts", "What components go into RDQ5? I need the full bill of parts.",
     {"ids": ["p16601", "p16603", "p16614", "p16615", "p16616", "p16617", "p16618"]}),
    ("product_parts", "Which parts does the bail arm spring BRS14 use?",
     {"ids": ["p16619", "p16609", "p16610", "p16614"]}),
    # before_after
    ("before_after", "On FKN9, which operations must be finished directly before the retaining clip is snapped in?",
     {"all": ["Insert click spring", "Fit belleville washer"], "none": ["Drag torque check", "Grease drag washers"]}),
    ("before_after", "What has to be completed, directly or indirectly, before the belleville washer goes on in FKN9?",
     {"all": ["Load knob shell", "Grease drag washers", "Stack drag washers"],
      "none": ["Insert click spring", "Snap retaining clip", "Drag torque check"]}),
    ("before_after", "Which operations can start immediately once step 1 of FKN9 is done?",
     {"all": ["Grease drag washers", "Insert click spring"], "none": ["Stack drag washers", "Drag torque check"]}),
    ("before_after", "Which ops does op 60 on the BSC27 sheet wait for directly?",
     {"all": ["Seat spring in housing", "Insert bail plunger"], "none": ["Close cover", "Snap test"]}),
    ("before_after", "Does the plunger bushing on BSC27 have to be pressed before the torsion spring is wound?",
     {"yes": False}),
    ("before_after", "On BRS14, must the arm spring be hooked before the pivot screw is driven?", {"yes": True}),
    ("before_after", "List all operations that precede the trip test on BRS14.",
     {"all": ["Load bail arm", "Wind arm spring", "Press pivot bushing", "Hook arm spring", "Drive pivot screw"]}),
    ("before_after", "In RDQ5, what is done immediately after the adjustment screw is threaded in?",
     {"all": ["Fit knob cap"], "none": ["Click and torque test", "Insert drag spring", "Stack drag washers"]}),
    # times
    ("times", "How long is allowed for step 3 of FKN9?", {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "What is the total assembly time of the front drag knob?",
     {"pattern": r"\b370\b|6 ?min(ute)?s?,? (and )?10 ?s"}),
    ("times", "State the standard time for closing the cover on BSC27.", {"pattern": r"\b45\b"}),
    ("times", "Sum of all operation times for the bail spring cartridge BSC27?", {"pattern": r"\b270\b|4\.5 ?min"}),
    ("times", "How many seconds does the grease going into the spring cavity take on BSC27?", {"pattern": r"\b20\b"}),
    ("times", "Time for step 3 of BRS14?", {"pattern": r"\b30\b"}),
    ("times", "What does the BRS14 bail arm spring take in total, start to finish?",
     {"pattern": r"\b280\b|4 ?min(ute)?s?,? (and )?40 ?s"}),
    ("times", "Is the drag torque check on FKN9 specified at two minutes?", {"yes": True}),
    # counts
    ("counts", "How many operations are in the FKN9 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of steps on the BSC27 sheet?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does RDQ5 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers are used on BRS14?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many felt drag washers are built into one FKN9 knob?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "Does the BRS14 process consist of six operations?", {"yes": True}),
    # products_using
    ("products_using", "Which products use the torque driver?", products(["BSC27", "RDQ5", "BRS14"], ["FKN9"])),
    ("products_using", "On which assemblies are the spring tweezers needed?",
     products(["FKN9", "BSC27", "RDQ5"], ["BRS14"])),
    ("products_using", "Name every product whose routing calls for washer tweezers.",
     products(["FKN9", "RDQ5"], ["BSC27", "BRS14"])),
    ("products_using", "Which products consume part p16614?", products(["BSC27", "RDQ5", "BRS14"], ["FKN9"])),
    ("products_using", "In which products are the felt drag washers p16601 fitted?",
     products(["FKN9", "RDQ5"], ["BSC27", "BRS14"])),
    ("products_using", "Which of our products are checked on the bail trip gauge?",
     products(["BSC27", "BRS14"], ["FKN9", "RDQ5"])),
    # loose_step
    ("loose_step", "What tool closes up the FKN9 knob with the clip?", {"all": ["circlip pliers"]}),
    ("loose_step", "On BSC27, what is the operation called where the plunger goes into the bushing?",
     {"all": ["Insert bail plunger"]}),
    ("loose_step", "For BSC27, the op where the wound spring gets moved over into the housing - what is it called and "
     "which tool does it use?", {"all": ["Seat spring in housing", "spring hook"]}),
    ("loose_step", "Which parts go in when the cap is fastened on RDQ5?", {"ids": ["p16618", "p16614"]}),
    ("loose_step", "On BRS14, how long does it take to get the spring leg over the post on the arm?",
     {"pattern": r"\b60\b|\b1 ?min"}),
    ("loose_step", "Which RDQ5 operation is the one where the coil spring is dropped into the bore?",
     {"all": ["Insert drag spring"]}),
    # part_ref
    ("part_ref", "What is p16617 used for?", {"all": ["adjustment screw"]}),
    ("part_ref", "How many of p16603 go into one FKN9?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which BSC27 operation consumes p16611?", {"all": ["Insert bail plunger"]}),
    ("part_ref", "In which step of BRS14 is p16610 fitted?", {"all": ["Press pivot bushing"]}),
    ("part_ref", "Is p16609 the bail torsion spring?", {"yes": True}),
    # refuse
    ("refuse", "What torque is the driver set to when the BSC27 cover screws are tightened?", {"refuse": True}),
    ("refuse", "How long does the whole RDQ5 rear drag knob assembly take?", {"refuse": True}),
    ("refuse", "What slip torque must the FKN9 knob reach at full drag to pass?", {"refuse": True}),
    ("refuse", "How many clicks should the rear drag knob give over its full adjustment range?", {"refuse": True}),
    ("refuse", "What is the unit cost of the bail arm used on BRS14?", {"refuse": True}),
    ("refuse", "Who approved revision B of the FKN9 routing?", {"refuse": True}),
    ("refuse", "What is the first operation of the lever drag knob LDK3?", {"refuse": True}),
    ("refuse", "What wire diameter is specified for the bail torsion spring?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
