"""Write questions.jsonl of the blind31 held-out set (run from this folder).

    python3 make_questions.py

Expectations follow the committed documents in docs/ (times in seconds, as the knowledge base
stores them). Expect keys: see HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def count(n: int, what: str) -> str:
    """A tolerant pattern: the number and the noun, in either order."""
    return rf"(\b{n}\b.*({what})|({what}).*\b{n}\b)"


def secs(n: int) -> str:
    """A time in seconds: the number followed by s / sec / seconds."""
    return rf"\b{n}(\.0+)?\s*(s\b|sec)"


LPA31_PARTS = [f"p{n}" for n in range(4101, 4113)]
CTH31_PARTS = [f"p{n}" for n in range(4120, 4129)] + ["p4105"]
VGZ31_PARTS = [f"p{n}" for n in range(4140, 4149)]
TSM31_PARTS = [f"p{n}" for n in range(4160, 4171)] + ["p4112"]

Q = [
    # first_last
    ("first_last", "Which operation starts off the label applicator head LPA31?", {"all": ["Mount base plate"]}),
    ("first_last", "What's the very last thing done on CTH31 before it leaves the cell?", {"all": ["Torque calibration"]}),
    ("first_last", "first op on the vacuum gripper?", {"all": ["Mount gripper frame"]}),
    ("first_last", "Which operation closes out the VGZ31 build?", {"all": ["Leak-down test"]}),
    ("first_last", "TSM31 - what's the opening step?", {"all": ["Set up sealing frame"]}),
    ("first_last", "Could you tell me the final operation for the tray sealer module?", {"all": ["Seal trial"]}),
    ("first_last", "On LPA31, what do we wrap up with?", {"all": ["Dispense test"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build LPA31?",
     {"all": ["base plate fixture", "hex key", "sensor alignment gauge", "crimping tool", "applicator test stand"]}),
    ("product_tools", "I'm kitting out the cap torque head station. What tools and fixtures should be there?",
     {"all": ["housing fixture", "arbor press", "torque screwdriver", "torque analyser"]}),
    ("product_tools", "list the tooling for VGZ31 please",
     {"all": ["assembly nest", "hex key", "hose cutter", "vacuum test rig"]}),
    ("product_tools", "What equipment is used on the tray sealer module TSM31?",
     {"all": ["frame jig", "nut runner", "blade setting gauge", "crimping tool"]}),
    ("product_tools", "Which tool is used in op 70 on the label applicator head?",
     {"all": ["sensor alignment gauge"], "none": ["crimping tool"]}),
    ("product_tools", "What tool does mounting the lift cylinder on TSM31 call for?",
     {"all": ["nut runner"], "none": ["blade setting gauge"]}),
    # product_parts
    ("product_parts", "Which part numbers go into LPA31?", {"ids": LPA31_PARTS}),
    ("product_parts", "What parts make up the cap torque head?", {"ids": CTH31_PARTS}),
    ("product_parts", "Can I get the parts list for the vacuum gripper VGZ31?", {"ids": VGZ31_PARTS}),
    ("product_parts", "tsm31 bill of parts", {"ids": TSM31_PARTS}),
    ("product_parts", "Which parts are fitted in op 40 of CTH31?", {"ids": ["p4123", "p4105"]}),
    # before_after
    ("before_after", "What comes right after op 50 on LPA31?",
     {"all": ["Attach rewind spindle"], "none": ["Dispense test", "Fit label sensor"]}),
    ("before_after", "On the label applicator head, which operations have to be done before the guide rollers are threaded?",
     {"all": ["Mount base plate", "Fit unwind spindle", "Mount drive roller"],
      "none": ["Install peel plate", "Fit label sensor", "Attach rewind spindle"]}),
    ("before_after", "CTH31: op 60 is directly waiting on which operations?",
     {"all": ["Fit magnetic clutch", "Assemble capping chuck"], "none": ["Attach servo motor", "Torque calibration"]}),
    ("before_after", "What follows Fit magnetic clutch on the cap torque head?",
     {"all": ["Mount chuck to spindle", "Attach servo motor"], "none": ["Press spindle bearings", "Clamp spindle housing"]}),
    ("before_after", "Before step 6 on the tray sealer module can start, what has to be finished directly?",
     {"all": ["Fit heating cartridges", "Install thermocouple", "Mount lift cylinder"],
      "none": ["Install tray nest", "Fit film cutter blade", "Connect controller"]}),
    ("before_after", "After step 8 on TSM31, what's next?",
     {"all": ["Connect controller"], "none": ["Fit film cutter blade", "Attach sealing head"]}),
    ("before_after", "Which steps of TSM31 depend, directly or indirectly, on Mount heater plate?",
     {"all": ["Fit heating cartridges", "Install thermocouple", "Attach sealing head", "Fit film cutter blade",
              "Connect controller", "Seal trial"], "none": ["Install tray nest", "Mount lift cylinder"]}),
    ("before_after", "On the vacuum gripper, which step comes immediately before the pressure switch is attached?",
     {"all": ["Route vacuum hoses"], "none": ["Fit quick-change flange", "Leak-down test"]}),
    ("before_after", "Everything that must be complete on LPA31 before op 80 can begin?",
     {"all": ["Mount base plate", "Fit unwind spindle", "Install peel plate", "Mount drive roller",
              "Thread guide rollers", "Attach rewind spindle", "Fit label sensor"], "none": ["Dispense test"]}),
    # times (seconds)
    ("times", "How long does op 80 on LPA31 take?", {"pattern": secs(90)}),
    ("times", "Time for mounting the drive roller on the label applicator head?", {"pattern": secs(75)}),
    ("times", "What's the total assembly time of LPA31?", {"pattern": secs(540)}),
    ("times", "How many seconds does pressing the spindle bearings take on CTH31?", {"pattern": secs(90)}),
    ("times", "standard time of op 80 on the cap torque head?", {"pattern": secs(180)}),
    ("times", "What is the total work content for CTH31, all operations together?", {"pattern": secs(750)}),
    ("times", "How long is step 3 on VGZ31?", {"pattern": secs(90)}),
    ("times", "How much time is allowed for the leak-down test on the vacuum gripper?", {"pattern": secs(120)}),
    ("times", "Total time to assemble one VGZ31 vacuum gripper?", {"pattern": secs(415)}),
    # counts
    ("counts", "How many steps does LPA31 have?", {"pattern": count(9, "steps?|operations?")}),
    ("counts", "How many operations are there on the tray sealer module?", {"pattern": count(10, "steps?|operations?")}),
    ("counts", "How many distinct part numbers are in CTH31?", {"pattern": count(10, "parts?|part numbers?|components?")}),
    ("counts", "Number of tools for the vacuum gripper?", {"pattern": count(4, "tools?")}),
    ("counts", "How many different part numbers does TSM31 use?", {"pattern": count(12, "parts?|part numbers?|components?")}),
    ("counts", "how many steps are in the VGZ31 work instruction", {"pattern": count(7, "steps?|operations?")}),
    ("counts", "How many tools does the cap torque head need altogether?", {"pattern": count(4, "tools?")}),
    # products_using
    ("products_using", "Which products use the hex key?", {"all": ["LPA31", "VGZ31"], "none": ["CTH31", "TSM31"]}),
    ("products_using", "Where is the crimping tool needed?", {"all": ["LPA31", "TSM31"], "none": ["CTH31", "VGZ31"]}),
    ("products_using", "Which products is p4105 used in?", {"all": ["LPA31", "CTH31"], "none": ["VGZ31", "TSM31"]}),
    ("products_using", "What products contain the wiring harness p4112?", {"all": ["LPA31", "TSM31"], "none": ["CTH31", "VGZ31"]}),
    ("products_using", "Which assemblies need the torque screwdriver?", {"all": ["CTH31"], "none": ["LPA31", "VGZ31", "TSM31"]}),
    ("products_using", "Who uses the arbor press?", {"all": ["CTH31"], "none": ["LPA31", "VGZ31", "TSM31"]}),
    ("products_using", "Which products are the socket head screws fitted to?", {"all": ["LPA31", "CTH31"], "none": ["VGZ31", "TSM31"]}),
    ("products_using", "What product gets assembled with the nut runner?", {"all": ["TSM31"], "none": ["LPA31", "CTH31", "VGZ31"]}),
    # loose_step
    ("loose_step", "Where does the gap sensor get fitted on LPA31?", {"all": ["Fit label sensor"]}),
    ("loose_step", "Which step on the cap torque head handles the servo?", {"all": ["Attach servo motor"]}),
    ("loose_step", "At which point do the suction cups go on the VGZ31?", {"all": ["Install suction cups"]}),
    ("loose_step", "Which TSM31 operation deals with the thermocouple?", {"all": ["Install thermocouple"]}),
    ("loose_step", "When do the bearings go into the housing on the cap torque head?", {"all": ["Press spindle bearings"]}),
    ("loose_step", "Which step takes care of the hoses on the vacuum gripper?", {"all": ["Route vacuum hoses"]}),
    ("loose_step", "Where in the tray sealer build is the blade put in?", {"all": ["Fit film cutter blade"]}),
    # part_ref
    ("part_ref", "What is p4107?", {"all": ["stepper motor"]}),
    ("part_ref", "Which step uses p4163?", {"all": ["Fit heating cartridges"]}),
    ("part_ref", "How many p4143 go into the vacuum gripper?", {"pattern": r"\b4\b"}),
    ("part_ref", "p4121 - what part is that and where is it used?", {"all": ["angular contact bearing", "Press spindle bearings"]}),
    ("part_ref", "Which product is p4168 for?", {"all": ["TSM31"], "none": ["LPA31", "CTH31", "VGZ31"]}),
    ("part_ref", "How many guide rollers p4108 are needed on LPA31?", {"pattern": r"\b3\b"}),
    # refuse
    ("refuse", "What torque is the magnetic clutch on CTH31 set to?", {"refuse": True}),
    ("refuse", "What colour is the base plate of the label applicator head?", {"refuse": True}),
    ("refuse", "Who supplies the suction cups for VGZ31?", {"refuse": True}),
    ("refuse", "How much does the servo motor on the cap torque head cost?", {"refuse": True}),
    ("refuse", "How long does the seal trial take on TSM31?", {"refuse": True}),
    ("refuse", "What's the first step on the carton erector CER77?", {"refuse": True}),
    ("refuse", "What happens in step 12 of VGZ31?", {"refuse": True}),
    ("refuse", "What sealing temperature is used for the seal trial on the tray sealer module?", {"refuse": True}),
    ("refuse", "What labelling speed, in labels per minute, is LPA31 rated for?", {"refuse": True}),
    ("refuse", "What is op 100 on the cap torque head?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
