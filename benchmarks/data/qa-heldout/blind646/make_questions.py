"""Write questions.jsonl of the blind646 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products are checked with whole-word look-ahead patterns
(`(?s)` so a multi-line answer still matches) plus `none` for the products that must not be named.
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("TSC19", "SMX27", "PBD14", "DKN8")


def products(*ids):
    pattern = "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)
    return {"pattern": pattern, "none": [p for p in PRODUCTS if p not in ids]}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "whats the first thing u do on tsc19", all=["Load cartridge housing"])
q("first_last", "last op for the smx27 cartridge?", all=["Leak test"])
q("first_last", "pbd14 where do i start", all=["Clamp knob body"])
q("first_last", "dkn8 final step", all=["Visual check"])
q("first_last", "what do we finish the thermostatic cartridge with", all=["Flow and temperature test"])
q("first_last", "openin step on the three way diverter knob", all=["Seat knob body"])

# product_tools
q("product_tools", "tools needed for tsc19",
  all=["housing fixture", "element press", "spring compressor", "shuttle pliers", "O-ring cone",
       "torque wrench", "stop setting gauge", "flow test rig"])
q("product_tools", "which tools do i need on the smx27 line",
  all=["cartridge nest", "disc gripper", "O-ring cone", "spindle press", "torque wrench", "flow test rig"])
q("product_tools", "list every tool for pbd14 pls",
  all=["knob fixture", "button press", "spring hook", "knob press", "hex key", "diverter test stand"])
q("product_tools", "what tools does dkn8 take",
  all=["knob fixture", "knob press", "insert roller", "pad printer", "hex key", "inspection lamp"])
q("product_tools", "push button diverter knob - what do i use tool wise start to finish",
  all=["knob fixture", "button press", "spring hook", "knob press", "hex key", "diverter test stand"])

# product_parts
q("product_parts", "all the parts in tsc19",
  ids=["p16120", "p16123", "p16124", "p16125", "p16126", "p16127", "p16128"])
q("product_parts", "smx27 parts list",
  ids=["p16120", "p16129", "p16130", "p16131", "p16132", "p16133"])
q("product_parts", "wich parts go into the pbd14",
  ids=["p16121", "p16122", "p16134", "p16135", "p16136", "p16137"])
q("product_parts", "bill of materials for dkn8",
  ids=["p16121", "p16122", "p16137", "p16138", "p16139"])

# before_after
q("before_after", "tsc19 what comes right after fitting the o-rings",
  all=["Screw in spindle head"], none=["Set temperature stop"])
q("before_after", "smx27 what has to be done before the lever spindle goes in",
  all=["Lay moving disc", "Fit base O-rings"], none=["Tighten cap nut", "Leak test"])
q("before_after", "pbd14 can i put the cover cap on before the retaining screw", yes=False)
q("before_after", "on tsc19 does the wax element have to be in before the spindle head gets screwed in", yes=True)
q("before_after", "smx27 do i need the fixed disc in before fitting the base o-rings", yes=False)
q("before_after", "dkn8 whats next after the pad printing", all=["Drive retaining screw"], none=["Visual check"])
q("before_after", "everything that has to be done before fit retaining screw on pbd14, all the way back",
  all=["Clamp knob body", "Insert push button", "Fit button spring", "Press splined adapter"],
  none=["Snap on cover cap", "Function check"])

# times
q("times", "how long is step 6 on tsc19", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "tsc19 total time", pattern=r"\b450\b|\b7\.5 ?min")
q("times", "smx27 leak test takes how long", pattern=r"\b150\b|\b2\.5 ?min")
q("times", "std time for op 40 on smx27", pattern=r"\b60(\.0)? ?(s\b|sec)|\b1(\.0)? ?min")
q("times", "pbd14 how much time for pressing the splined adapter in", pattern=r"\b40\b")
q("times", "total cycle time pbd14", pattern=r"\b225\b|\b3\.75 ?min")
q("times", "smx27 whole cartridge start to finish how long", pattern=r"\b480\b|\b8 ?min")

# counts
q("counts", "how many steps tsc19", pattern=r"\b(8|eight)\b")
q("counts", "number of ops in dkn8", pattern=r"\b(7|seven)\b")
q("counts", "how many different tools on smx27", pattern=r"\b(6|six)\b")
q("counts", "how many o-rings go on the smx27", pattern=r"\b(3|three)\b")
q("counts", "dkn8 how many grip inserts", pattern=r"\b(2|two)\b")
q("counts", "how many distinct part numbers in pbd14", pattern=r"\b(6|six)\b")

# products_using
q("products_using", "which products use the torque wrench", **products("TSC19", "SMX27"))
q("products_using", "where is the hex key used", **products("PBD14", "DKN8"))
q("products_using", "what products take p16120", **products("TSC19", "SMX27"))
q("products_using", "p16137 is in which products", **products("PBD14", "DKN8"))
q("products_using", "knob press, which products need it", **products("PBD14", "DKN8"))
q("products_using", "flow test rig gets used on what", **products("TSC19", "SMX27"))

# loose_step
q("loose_step", "tsc19 when the spring gets squashed down onto the element what tool do i grab",
  all=["spring compressor"])
q("loose_step", "smx27 putting the movable ceramic plate on top, which part number", ids=["p16131"])
q("loose_step", "pbd14 the spring behind the button, how long is that", pattern=r"\b20\b")
q("loose_step", "dkn8 the rubber grip bit, what tool", all=["insert roller"])
q("loose_step", "on smx27 when the brass nut goes on and gets done up, what do i use", all=["torque wrench"])
q("loose_step", "dkn8 which step is it where the symbols get printed on the face",
  pattern=r"Print position symbols|step 4\b")

# part_ref
q("part_ref", "what is p16124 for", all=["wax thermostat element"])
q("part_ref", "how many of p16120 in tsc19", pattern=r"\b(2|two)\b")
q("part_ref", "p16133 whats that", all=["cap nut"])
q("part_ref", "where does p16139 go", all=["grip insert"], pattern=r"\bDKN8\b")
q("part_ref", "p16136 which step is it used", all=["Fit button spring"])

# refuse
q("refuse", "what torque does the retaining screw on pbd14 get", refuse=True)
q("refuse", "dkn8 how long does the pad printing take", refuse=True)
q("refuse", "who supplies the ceramic discs for smx27", refuse=True)
q("refuse", "whats the max water pressure tsc19 is rated for", refuse=True)
q("refuse", "how many pbd14 knobs do we build per shift", refuse=True)
q("refuse", "whats the scrap rate on smx27", refuse=True)
q("refuse", "who signs off the visual check on dkn8", refuse=True)
q("refuse", "what thread size is the smx27 cap nut", refuse=True)

if __name__ == "__main__":
    for row in Q:
        if "pattern" in row["expect"]:
            re.compile(row["expect"]["pattern"])
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row) + "\n")
    counts = {}
    for row in Q:
        counts[row["category"]] = counts.get(row["category"], 0) + 1
    print(len(Q), counts)
