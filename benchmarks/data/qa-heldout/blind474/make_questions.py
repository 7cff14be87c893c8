"""Write questions.jsonl of the blind474 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KIND = {
    "CSB7": "camping stove burner head",
    "BCR3": "butane canister regulator",
    "TPR9": "two-stage propane regulator",
    "MFB6": "multi-fuel stove burner",
}


def products(*ids: str) -> dict:
    """Every named product (by ID or kind, whole words); the others must not be named."""
    look = "".join(rf"(?=.*\b({i}|{KIND[i]})\b)" for i in ids)
    return {"pattern": "(?s)" + look, "none": [i for i in KIND if i not in ids]}


def num(*alts: str) -> dict:
    return {"pattern": "|".join(alts)}


Q = [
    # first_last (6)
    ("first_last", "What is the first operation in the CSB7 burner head routing?", {"all": ["Clamp burner body"]}),
    ("first_last", "Which operation closes out the BCR3 canister regulator routing?", {"all": ["Leak test"]}),
    ("first_last", "Where does assembly of the two-stage propane regulator TPR9 begin?", {"all": ["Clamp regulator housing"]}),
    ("first_last", "Please state the final operation performed on the MFB6 multi-fuel burner.", {"all": ["Hot burn test"]}),
    ("first_last", "On the MFB6, what is done first?", {"all": ["Clamp generator tube"]}),
    ("first_last", "Can you confirm that the leak test is the last operation on TPR9?", {"yes": True}),
    # product_tools (5)
    ("product_tools", "List every tool required to assemble the CSB7 burner head.",
     {"all": ["holding fixture", "arbor press", "alignment gauge", "O-ring cone", "torque wrench",
              "pot support jig", "flame test rig"]}),
    ("product_tools", "What equipment does the BCR3 routing call for, across all operations?",
     {"all": ["vice fixture", "arbor press", "diaphragm locator", "torque wrench", "filter pusher",
              "pressure gauge", "leak test bench"]}),
    ("product_tools", "Which tools are needed for the TPR9 regulator?",
     {"all": ["vice fixture", "arbor press", "diaphragm locator", "torque wrench", "filter pusher",
              "leak test bench"]}),
    ("product_tools", "I need the complete tool list for building an MFB6 burner.",
     {"all": ["holding fixture", "brazing torch", "jet spanner", "O-ring cone", "nut driver", "flame test rig"]}),
    ("product_tools", "Is a pressure gauge used anywhere in the TPR9 assembly instruction?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "Give me the full parts list for the CSB7 with part numbers.",
     {"ids": ["p13240", "p13241", "p13242", "p13243", "p13244", "p13245", "p13246"]}),
    ("product_parts", "Which part numbers go into a butane canister regulator BCR3?",
     {"ids": ["p13243", "p13245", "p13247", "p13248", "p13249", "p13250", "p13251", "p13252", "p13253"]}),
    ("product_parts", "What components are consumed when building one TPR9?",
     {"ids": ["p13245", "p13249", "p13253", "p13254", "p13255", "p13256", "p13257"]}),
    ("product_parts", "Bill of materials for MFB6, please.",
     {"ids": ["p13241", "p13243", "p13244", "p13258", "p13259"]}),
    # before_after (7)
    ("before_after", "Which operations immediately precede mounting the flame spreader on the CSB7?",
     {"all": ["Fit mixing tube", "Insert inlet O-ring"],
      "none": ["Press jet nipple", "Attach pot supports", "Flame test"]}),
    ("before_after", "For BCR3, what all has to be completed, directly or indirectly, before the outlet pressure can be adjusted?",
     {"all": ["Clamp regulator body", "Press valve seat", "Fit diaphragm", "Mount bonnet",
              "Fit canister connector", "Insert inlet filter"], "none": ["Leak test"]}),
    ("before_after", "Once both chambers of the TPR9 have been closed, which operation follows next?",
     {"all": ["Insert inlet filter"], "none": ["Leak test", "Clamp regulator housing"]}),
    ("before_after", "On TPR9, what must be finished before the low-pressure diaphragm can be fitted?",
     {"all": ["Clamp regulator housing", "Press second-stage seat"],
      "none": ["Press first-stage seat", "Fit high-pressure diaphragm", "Close both chambers"]}),
    ("before_after", "In the MFB6 instruction, which step comes directly after brazing the preheat cup?",
     {"all": ["Screw in jet nipple"], "none": ["Fit fuel line O-ring", "Clamp generator tube"]}),
    ("before_after", "Does the CSB7 routing require the mixing tube to be fitted before the inlet O-ring goes in?",
     {"yes": False}),
    ("before_after", "Which BCR3 operations depend, directly or further down the line, on fitting the canister connector?",
     {"all": ["Insert inlet filter", "Adjust outlet pressure", "Leak test"],
      "none": ["Press valve seat", "Fit diaphragm", "Mount bonnet", "Clamp regulator body"]}),
    # times (7)
    ("times", "How long is step 5 of the CSB7 routing?", num(r"\b90\b", r"1\.5\s*min")),
    ("times", "What is the total work content of one CSB7 burner head?", num(r"\b380\b", r"6\s*min\w*\s*(and\s*)?20")),
    ("times", "What standard time is allowed for mounting the bonnet on BCR3?", num(r"\b120\b", r"\b2\s*min")),
    ("times", "Sum of all operation times for the BCR3 regulator?", num(r"\b600\b", r"\b10\s*min")),
    ("times", "How much time does the hot burn test on the MFB6 take?", num(r"\b180\b", r"\b3\s*min")),
    ("times", "Add up the step times of the MFB6: what is the total?", num(r"\b430\b", r"7\s*min\w*\s*(and\s*)?10")),
    ("times", "Is inserting the inlet filter on the BCR3 rated at 45 seconds?", {"yes": False}),
    # counts (6)
    ("counts", "How many operations make up the CSB7 routing?", num(r"\b7\b", r"\bseven\b")),
    ("counts", "How many distinct tools does the BCR3 routing use?", num(r"\b7\b", r"\bseven\b")),
    ("counts", "What is the number of steps in the TPR9 assembly instruction?", num(r"\b8\b", r"\beight\b")),
    ("counts", "How many different part numbers appear in the MFB6 work instruction?", num(r"\b5\b", r"\bfive\b")),
    ("counts", "Count the different tools a TPR9 needs.", num(r"\b6\b", r"\bsix\b")),
    ("counts", "How many distinct part numbers are on the BCR3 routing?", num(r"\b9\b", r"\bnine\b")),
    # products_using (6)
    ("products_using", "Which products call for a torque wrench?", products("CSB7", "BCR3", "TPR9")),
    ("products_using", "Where is the O-ring p13243 used? Name the products.", products("CSB7", "BCR3", "MFB6")),
    ("products_using", "Which of our products go through the flame test rig?", products("CSB7", "MFB6")),
    ("products_using", "Name the products that need the leak test bench.", products("BCR3", "TPR9")),
    ("products_using", "Which assemblies contain diaphragm p13249?", products("BCR3", "TPR9")),
    ("products_using", "Which products is the O-ring cone used on?", products("CSB7", "MFB6")),
    # loose_step (6)
    ("loose_step", "On the CSB7, what tool is used where the little brass jet gets pushed into the gas inlet?",
     {"all": ["arbor press"]}),
    ("loose_step", "How long does it take on CSB7 to hook in and fold out the legs that hold the pan?",
     num(r"\b60\b", r"\b1\s*min", r"one minute")),
    ("loose_step", "For the BCR3, how much time is given for setting the regulator so the gauge shows 30 mbar?",
     num(r"\b90\b", r"1\.5\s*min")),
    ("loose_step", "Which parts are fitted on BCR3 when the threaded connector for the gas canister goes into the inlet port?",
     {"ids": ["p13252", "p13243"]}),
    ("loose_step", "On TPR9, what equipment is used when the regulator is pressurised with nitrogen and the joints are sprayed?",
     {"all": ["leak test bench"]}),
    ("loose_step", "On MFB6, how long is the step where the small cup gets brazed onto the tube?",
     num(r"\b120\b", r"\b2\s*min")),
    # part_ref (5)
    ("part_ref", "What is part p13246 used for?", num(r"Attach pot supports", r"\bstep\s*6\b")),
    ("part_ref", "How many of p13245 does one TPR9 take?", num(r"\b6\b", r"\bsix\b")),
    ("part_ref", "In which BCR3 operation is p13251 installed?", num(r"Mount bonnet", r"\bop\.?\s*40\b")),
    ("part_ref", "What is p13259?", {"all": ["preheat cup"]}),
    ("part_ref", "On TPR9, at which step does p13253 go in, and with what tool?",
     {"all": ["Insert inlet filter", "filter pusher"]}),
    # refuse (8)
    ("refuse", "What tightening torque is specified for the flame spreader screws on the CSB7?", {"refuse": True}),
    ("refuse", "How long does pressing the second-stage seat take on the TPR9?", {"refuse": True}),
    ("refuse", "What is the total assembly time of a TPR9?", {"refuse": True}),
    ("refuse", "Who supplies the diaphragm used in the regulators?", {"refuse": True}),
    ("refuse", "What material is the CSB7 mixing tube made of?", {"refuse": True}),
    ("refuse", "At what test pressure is the TPR9 leak test carried out?", {"refuse": True}),
    ("refuse", "How many operators staff the BCR3 assembly line?", {"refuse": True}),
    ("refuse", "Which tool is used to crimp the hose clamp on the BCR3?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
