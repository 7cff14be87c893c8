"""Write questions.jsonl of the blind16 held-out set (run from this folder).

    ../../../../.venv/bin/python make_questions.py

Expectations follow the committed documents in docs/ (checked with `kb show`); the rules are
HELDOUT_RULES in assemplanner/bench/qa.py. Times are in seconds as the knowledge base stores them.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

# product mentions an answer may use: the ID or the kind ("controller" alone is not enough: the
# drone has a flight controller)
SPK = "(bsp5|speaker)"
DRN = "(tdr3|drone)"
CHG = "(ech6|charger)"
GCT = "(gct2|game controller|gamepad)"
NOT_SPK = ["BSP5", "speaker"]
NOT_DRN = ["TDR3", "drone"]
NOT_CHG = ["ECH6", "charger"]
NOT_GCT = ["GCT2", "game controller"]


def every(*alternatives: str) -> str:
    """A pattern that needs every one of the alternatives somewhere in the answer, in any order."""
    return "(?s)^" + "".join(f"(?=.*{a})" for a in alternatives)


def count(n: int, word: str, what: str) -> str:
    """A tolerant count pattern: '9 steps', 'nine distinct steps', 'steps: 9'."""
    num = f"({n}|{word})"
    return rf"\b{num}\b[^.\n]{{0,40}}\b{what}|\b{what}[^.\n]{{0,20}}[:=]\s*{n}\b"


def secs(n: int) -> str:
    return rf"\b{n}\s*(s|sec|secs|seconds)\b"


SPEAKER_TOOLS = ["assembly nest", "electric screwdriver", "hand press", "snap-fit fixture", "soldering iron",
                 "ESD tweezers", "bluetooth test station"]
DRONE_TOOLS = ["drone fixture", "precision screwdriver", "ESD tweezers", "soldering iron", "prop tool", "test cage"]
CHARGER_TOOLS = ["holding fixture", "board gripper", "soldering iron", "torque screwdriver", "potting dispenser",
                 "hi-pot tester"]
CONTROLLER_TOOLS = ["controller nest", "hand press", "electric screwdriver", "flat-nose pliers",
                    "controller test rig"]

Q = [
    # ------------------------------------------------------------------ first_last (7)
    ("first_last", "what's the very first thing done on the speaker?", {"all": ["Place front grille"]}),
    ("first_last", "Which operation closes out the drone routing?", {"all": ["Flight test"]}),
    ("first_last", "Could you tell me how the charger assembly starts?", {"all": ["Place lower case"]}),
    ("first_last", "game controller - final step", {"all": ["Function test"]}),
    ("first_last", "I'm setting up the end-of-line station for ECH6. What's the last operation in its instruction?",
     {"all": ["Hi-pot test"]}),
    ("first_last", "what's the opening op on TDR3?", {"all": ["Place centre frame"]}),
    ("first_last", "And what does the speaker finish with?", {"all": ["Pairing test"]}),
    # ------------------------------------------------------------------ product_tools (6)
    ("product_tools", "Which tools does the bluetooth speaker routing call for?",
     {"all": SPEAKER_TOOLS, "none": ["precision screwdriver", "torque screwdriver"]}),
    ("product_tools", "tooling list for the drone pls",
     {"all": DRONE_TOOLS, "none": ["electric screwdriver", "hand press"]}),
    ("product_tools", "We're kitting a new station for the e-scooter charger. What equipment does the operator need?",
     {"all": CHARGER_TOOLS, "none": ["electric screwdriver", "precision screwdriver"]}),
    ("product_tools", "what tools go into building GCT2",
     {"all": CONTROLLER_TOOLS, "none": ["ESD tweezers", "soldering iron"]}),
    ("product_tools", "Which tool is used at op 80 of the drone?", {"all": ["prop tool"]}),
    ("product_tools", "On the controller, what do they use to close up the back shell?",
     {"all": ["electric screwdriver"], "none": ["flat-nose pliers", "hand press"]}),
    # ------------------------------------------------------------------ product_parts (5)
    ("product_parts", "Give me the bill of materials for the speaker.",
     {"ids": [f"p{n}" for n in range(3401, 3410)]}),
    ("product_parts", "which part numbers end up in the toy drone?",
     {"ids": ["p3403"] + [f"p{n}" for n in range(3420, 3429)]}),
    ("product_parts", "ECH6 parts list", {"ids": [f"p{n}" for n in range(3440, 3449)]}),
    ("product_parts", "Hi, could you list all the components that go into the game controller?",
     {"ids": [f"p{n}" for n in range(3460, 3469)]}),
    ("product_parts", "What parts are needed when the heat sink gets attached on the charger?",
     {"ids": ["p3443", "p3444", "p3445"]}),
    # ------------------------------------------------------------------ before_after (9)
    ("before_after", "On the speaker, which steps come directly before step 5?",
     {"all": ["Mount woofer", "Press in tweeter"], "none": ["Place front grille", "Fit battery pack"]}),
    ("before_after", "drone: what follows op 30 directly",
     {"all": ["Solder motor wires", "Install receiver"], "none": ["Close canopy", "Clip battery tray"]}),
    ("before_after", "Before the canopy can go on the drone, what all has to be done?",
     {"all": ["Place centre frame", "Mount motors", "Fit flight controller", "Solder motor wires",
              "Install receiver", "Clip battery tray"],
      "none": ["Mount propellers", "Fit prop guards", "Flight test"]}),
    ("before_after", "Once the main board is mounted in the controller, what's next?",
     {"all": ["Connect rumble motors", "Insert battery"], "none": ["Close back shell", "Function test"]}),
    ("before_after", "GCT2 step 7 - immediate predecessors?",
     {"all": ["Connect rumble motors", "Insert battery"], "none": ["Mount main board", "Fit face buttons"]}),
    ("before_after", "What does step 6 of the speaker directly depend on?",
     {"all": ["Fit battery pack", "Solder driver leads"], "none": ["Mount woofer", "Press in tweeter"]}),
    ("before_after", "which speaker steps come after the battery pack is fitted, all the way to the end?",
     {"all": ["Connect battery", "Close housing", "Fit rubber feet", "Pairing test"],
      "none": ["Mount woofer", "Press in tweeter", "Solder driver leads"]}),
    ("before_after", "What has to happen right before the hi-pot test on the charger?",
     {"all": ["Close case"], "none": ["Pot electronics", "Connect output cable"]}),
    ("before_after", "Drone again - after the battery tray is clipped on, which op is next?",
     {"all": ["Close canopy"], "none": ["Mount propellers", "Flight test"]}),
    # ------------------------------------------------------------------ times (9)
    ("times", "How long is step 5 on the speaker?", {"pattern": secs(90)}),
    ("times", "time for op 20, TDR3", {"pattern": secs(120)}),
    ("times", "What's the total assembly time of the drone?", {"pattern": secs(675)}),
    ("times", "If one person builds a whole speaker, how many seconds of work is that?", {"pattern": secs(455)}),
    ("times", "total work content for the e-scooter charger", {"pattern": secs(485)}),
    ("times", "How much time is allowed for potting the charger electronics?", {"pattern": secs(120)}),
    ("times", "charger step 4 duration?", {"pattern": secs(45)}),
    ("times", "Quick one: how long does the drone's flight test take?", {"pattern": secs(180)}),
    ("times", "On the speaker, how long does it take to stick the feet on?", {"pattern": secs(25)}),
    # ------------------------------------------------------------------ counts (7)
    ("counts", "How many steps are in the speaker routing?", {"pattern": count(9, "nine", "(steps|operations)")}),
    ("counts", "how many different parts does the drone use",
     {"pattern": count(10, "ten", "(parts|part numbers|components|distinct parts|different parts)")}),
    ("counts", "Number of tools needed for ECH6?", {"pattern": count(6, "six", "(tools|distinct tools|different tools)")}),
    ("counts", "how many operations does it take to build the game controller?",
     {"pattern": count(8, "eight", "(steps|operations)")}),
    ("counts", "Could you count the distinct part numbers in the controller for me?",
     {"pattern": count(9, "nine", "(parts|part numbers|components|distinct parts|different parts)")}),
    ("counts", "speaker: how many different tools", {"pattern": count(7, "seven", "(tools|distinct tools|different tools)")}),
    ("counts", "How many screws go into closing the speaker housing?", {"pattern": r"\b(6|six)\b", "all": ["screw"]}),
    # ------------------------------------------------------------------ products_using (8)
    ("products_using", "Which products use the electric screwdriver?",
     {"pattern": every(SPK, GCT), "none": NOT_DRN + NOT_CHG}),
    ("products_using", "where do we need a soldering iron",
     {"pattern": every(SPK, DRN, CHG), "none": NOT_GCT}),
    ("products_using", "Which products is p3403 built into?",
     {"pattern": every(SPK, DRN), "none": NOT_CHG + NOT_GCT}),
    ("products_using", "If the ESD tweezers go missing, which products are affected?",
     {"pattern": every(SPK, DRN), "none": NOT_CHG + NOT_GCT}),
    ("products_using", "what gets assembled with the hand press?",
     {"pattern": every(SPK, GCT), "none": NOT_DRN + NOT_CHG}),
    ("products_using", "Torque screwdriver - which products use it?",
     {"pattern": CHG, "none": NOT_SPK + NOT_DRN + NOT_GCT}),
    ("products_using", "which products need the precision screwdriver",
     {"pattern": DRN, "none": NOT_SPK + NOT_CHG + NOT_GCT}),
    ("products_using", "Which product does part p3465 go into?",
     {"pattern": GCT, "none": NOT_SPK + NOT_DRN + NOT_CHG}),
    # ------------------------------------------------------------------ loose_step (7)
    ("loose_step", "Where does the tweeter get fitted on the speaker?", {"all": ["Press in tweeter"]}),
    ("loose_step", "which drone op handles the radio receiver?", {"all": ["Install receiver"]}),
    ("loose_step", "At what point does the potting compound go into the charger?", {"all": ["Pot electronics"]}),
    ("loose_step", "controller - when does the battery go in", {"all": ["Insert battery"]}),
    ("loose_step", "Which speaker step takes care of the rubber feet?", {"all": ["Fit rubber feet"]}),
    ("loose_step", "On the drone, at which operation are the motor leads soldered to the flight controller?",
     {"all": ["Solder motor wires"]}),
    ("loose_step", "where does the IEC inlet get connected on the e-scooter charger?", {"all": ["Solder mains inlet"]}),
    # ------------------------------------------------------------------ part_ref (6)
    ("part_ref", "What is p3406, and in which product and step is it used?",
     {"all": ["battery pack"], "pattern": every(SPK, "(step 4|fit battery pack)")}),
    ("part_ref", "p3427 - what part is that, which product, which op?",
     {"all": ["propeller"], "pattern": every(DRN, "(step 8|op 80|mount propellers)")}),
    ("part_ref", "Tell me about part p3445: what is it, which product, and at which steps?",
     {"all": ["M3 screw"], "pattern": every(CHG, "(step 4|attach heat sink)", "(step 7|close case)")}),
    ("part_ref", "what's p3464? need the product and the step number",
     {"all": ["main board"], "pattern": every(GCT, r"(step 3\b|press thumbsticks)")}),
    ("part_ref", "I found a bin labelled p3442. What is it and at which step of which product does it go in?",
     {"all": ["mains inlet"], "pattern": every(CHG, r"(step 3\b|solder mains inlet)")}),
    ("part_ref", "Part p3423: what is it, where is it fitted (product and operation), and how many per unit?",
     {"all": ["damping grommet"], "pattern": every(DRN, r"(step 3\b|op 30\b|fit flight controller)", r"\b(4|four)\b")}),
    # ------------------------------------------------------------------ refuse (10)
    ("refuse", "What torque do the housing screws on the speaker get?", {"refuse": True}),
    ("refuse", "what colour is the drone canopy", {"refuse": True}),
    ("refuse", "Who supplies the heat sink for the charger?", {"refuse": True}),
    ("refuse", "How much does the controller's Li-ion battery cost?", {"refuse": True}),
    ("refuse", "How long does the function test on the game controller take?", {"refuse": True}),
    ("refuse", "What's the first step for the smart watch SWT9?", {"refuse": True}),
    ("refuse", "What happens at step 12 of the e-scooter charger?", {"refuse": True}),
    ("refuse", "What soldering temperature should we use on the speaker's driver leads?", {"refuse": True}),
    ("refuse", "Which test voltage does the charger's hi-pot test use?", {"refuse": True}),
    ("refuse", "drone op 110 - what is done there?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for category, question, expect in Q:
            fh.write(json.dumps({"category": category, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
