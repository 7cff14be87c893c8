"""Write questions.jsonl of the blind630 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products are matched by whole-word patterns on the ID or the kind.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

LPD4 = r"(\bLPD4\b|low-profile focuser drawtube)"
CDT5 = r"(\bCDT5\b|compression-ring drawtube)"
FSB9 = r"(\bFSB9\b|finder scope bracket)"
QFB2 = r"(\bQFB2\b|quick-release finder bracket)"


def has(*products: str) -> str:
    """A pattern that needs every product named, anywhere in the answer."""
    return "(?s)" + "".join(f"(?=.*{p})" for p in products)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# --- first_last (6)
q("first_last", "Which operation opens the routing for the low-profile focuser drawtube LPD4?", all=["Mount drawtube"])
q("first_last", "What is the final operation on the CDT5 routing sheet?", all=["Run-out check"])
q("first_last", "Where does assembly of the finder scope bracket FSB9 begin?", all=["Clamp bracket base"])
q("first_last", "With which step is the quick-release finder bracket QFB2 completed?", all=["Release test"])
q("first_last", "Please state the last step of LPD4.", all=["Travel check"])
q("first_last", "Confirm: is Load drawtube the first operation of CDT5?", yes=True)

# --- product_tools (5)
q("product_tools", "List every tool required to build LPD4.",
  all=["drawtube fixture", "adhesive dispenser", "UV curing lamp", "strap wrench", "ring pliers", "torque driver", "dial gauge"])
q("product_tools", "What tooling has to be at the station for the compression-ring drawtube CDT5? Give the complete set.",
  all=["V-block fixture", "arbor press", "torque driver", "grease brush", "ring pliers", "label applicator", "dial gauge"])
q("product_tools", "Which tools does the FSB9 assembly instruction call for?",
  all=["bracket fixture", "arbor press", "ring spanner", "hex key", "screwdriver", "alignment target"], none=["torque driver"])
q("product_tools", "Enumerate the tools used across all operations of QFB2.",
  all=["bracket fixture", "assembly tweezers", "arbor press", "hex key", "torque driver", "test shoe"])
q("product_tools", "Is a strap wrench needed anywhere in the CDT5 routing?", yes=False)

# --- product_parts (4)
q("product_parts", "Give the full parts list, with part numbers, for the low-profile focuser drawtube.",
  ids=["p15840", "p15841", "p15842", "p15843", "p15844"])
q("product_parts", "Which part numbers are consumed in building CDT5?",
  ids=["p15844", "p15845", "p15846", "p15847", "p15848", "p15849", "p15850"])
q("product_parts", "What components go into the finder scope bracket FSB9? Include the part numbers.",
  ids=["p15851", "p15852", "p15853", "p15854", "p15855"])
q("product_parts", "Provide the bill of materials for QFB2 by part number.",
  ids=["p15855", "p15856", "p15857", "p15858", "p15859"])

# --- before_after (7)
q("before_after", "On LPD4, which operations must all be complete before the thumb screws can be set?",
  all=["Mount drawtube", "Bond bearing strips", "Cure strip adhesive", "Fit eyepiece adapter", "Insert clamp ring"],
  none=["Travel check"])
q("before_after", "What is the immediate predecessor of Cure strip adhesive in LPD4?",
  all=["Bond bearing strips"], none=["Fit eyepiece adapter", "Insert clamp ring", "Set thumb screws"])
q("before_after", "Op 60 on CDT5, Screw clamp collar: which operations feed directly into it?",
  all=["Fit draw stop", "Insert compression ring"], none=["Attach scale label", "Run-out check"])
q("before_after", "Does the CDT5 sheet require the tail bushing to be pressed before the collar thread is greased?", yes=False)
q("before_after", "For FSB9, name everything that has to be done before the alignment screws go in.",
  all=["Clamp bracket base", "Press pivot bushing", "Mount upper ring", "Fit spring plunger"], none=["Alignment check"])
q("before_after", "Once the spring plunger is fitted on FSB9, which operations still remain downstream of it?",
  all=["Insert alignment screws", "Alignment check"], none=["Press pivot bushing", "Mount upper ring"])
q("before_after", "In QFB2, what is the next operation after the lever pin has been pressed?",
  all=["Mount finder ring"], none=["Insert ring screws", "Release test"])

# --- times (7)
q("times", "What time is given for step 2 of LPD4?", pattern=r"\b90\b|1\.5\s*min")
q("times", "State the total assembly time of the low-profile focuser drawtube.",
  pattern=r"\b410\b|6\s*min(utes?)?,?\s*(and\s*)?50")
q("times", "How long is allowed on CDT5 for greasing the thread of the collar?", pattern=r"\b30\s*(s\b|sec)")
q("times", "Adding up every operation, how long does CDT5 take to assemble?",
  pattern=r"\b305\b|5\s*min(utes?)?,?\s*(and\s*)?5\s*s")
q("times", "What is the summed work content of QFB2?", pattern=r"\b295\b|4\s*min(utes?)?,?\s*(and\s*)?55")
q("times", "The release test on QFB2 is timed at two minutes, correct?", yes=False)
q("times", "How much time does operation 4 of QFB2 take?", pattern=r"\b60\b|\bone minute\b|\b1\s*min(ute)?\b")

# --- counts (6)
q("counts", "How many steps does the LPD4 routing contain?", pattern=r"\b7\b|\bseven\b")
q("counts", "What is the number of operations in the QFB2 process?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many operations are listed on the CDT5 routing sheet?", pattern=r"\b8\b|\beight\b")
q("counts", "How many distinct tools are needed for LPD4?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different part numbers appear in the FSB9 instruction?", pattern=r"\b5\b|\bfive\b")
q("counts", "In how many CDT5 operations is the torque driver used?", pattern=r"\b2\b|\btwo\b")

# --- products_using (6)
q("products_using", "Which products require the torque driver?", pattern=has(LPD4, CDT5, QFB2), none=["FSB9"])
q("products_using", "Where is the arbor press used? Name the products.", pattern=has(CDT5, FSB9, QFB2), none=["LPD4"])
q("products_using", "Which assemblies consume part p15844?", pattern=has(LPD4, CDT5), none=["FSB9", "QFB2"])
q("products_using", "In which products does p15855 appear?", pattern=has(FSB9, QFB2), none=["LPD4", "CDT5"])
q("products_using", "Which of our products need a hex key?", pattern=has(FSB9, QFB2), none=["LPD4", "CDT5"])
q("products_using", "Are ring pliers used on both LPD4 and CDT5?", yes=True)

# --- loose_step (6)
q("loose_step", "On LPD4, which operation is the one where the glue is set off under ultraviolet light?",
  all=["Cure strip adhesive"])
q("loose_step", "Which tool is used on CDT5 when the ring is put into the collar?", all=["ring pliers"])
q("loose_step", "Which CDT5 operation puts the focus sticker on the tube?", all=["Attach scale label"])
q("loose_step", "For FSB9, what tool is used to screw the plunger into the side of the base?", all=["hex key"])
q("loose_step", "On QFB2, which operation drives the pin through the lever, and with which tool?",
  all=["Press lever pin", "arbor press"])
q("loose_step", "What tool turns the adapter into the top of the LPD4 drawtube?", all=["strap wrench"])

# --- part_ref (5)
q("part_ref", "What is p15847 used for?", all=["draw stop"])
q("part_ref", "How many of p15855 are fitted on QFB2?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "What quantity of p15841 does LPD4 call for?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "In which FSB9 operation is p15852 installed?", all=["Press pivot bushing"])
q("part_ref", "Identify part p15859.", all=["finder ring"])

# --- refuse (8): the documents give no answer
q("refuse", "What is the total assembly time of the finder scope bracket FSB9?", refuse=True)
q("refuse", "To what torque must the thumb screws on LPD4 be tightened?", refuse=True)
q("refuse", "Who supplies the compression ring for CDT5?", refuse=True)
q("refuse", "What material is the dovetail foot of QFB2 made of?", refuse=True)
q("refuse", "What is the first step of the finder bracket FBR4?", refuse=True)
q("refuse", "What does a finished LPD4 drawtube weigh?", refuse=True)
q("refuse", "Which revision is the FSB9 assembly instruction at?", refuse=True)
q("refuse", "What batch size is specified for building QFB2?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
