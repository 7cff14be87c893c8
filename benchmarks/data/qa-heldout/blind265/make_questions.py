"""Write questions.jsonl of the blind265 held-out set (run from this folder). Expectations follow the documents
in docs/ and `kb show` (times in seconds as stored)."""

import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "Which operation opens the GSX6 gas spring routing?", all=["Clamp outer tube"])
q("first_last", "Confirm the final operation on the GSX6 before it leaves the cell.", all=["Stroke test"])
q("first_last", "what do they start with on the synchro-tilt SYM3", all=["Load base plate"])
q("first_last", "Is it true that SYM3 ends with the function check?", yes=True, all=["Function check"])
q("first_last", "First thing done when building a TTC5 cartridge?", all=["Mount cartridge housing"])
q("first_last", "Which step closes out the TTC5 instruction?", all=["Turning torque check"])

# product_tools
q("product_tools", "List every tool needed to assemble GSX6.",
  all=["tube vise", "arbor press", "rod guide sleeve", "seal installer", "charging station", "force test rig"])
q("product_tools", "I need the complete tool list for the SYM3 mechanism, please.",
  all=["mechanism fixture", "arbor press", "spring compressor", "torque driver", "label printer", "tilt test rig"])
q("product_tools", "Which tools does the TTC5 work instruction call for?",
  all=["assembly fixture", "spring compressor", "washer tweezers", "hex key", "torque driver", "torque gauge"])
q("product_tools", "Is it true that a torque driver is used somewhere on the GSX6?", yes=False)
q("product_tools", "Does anyone need a hex key on SYM3? yes or no", yes=False)

# product_parts
q("product_parts", "Give me all the part numbers in the GSX6 gas spring.",
  ids=["p5540", "p5541", "p5542", "p5543", "p5544"])
q("product_parts", "What parts make up SYM3? Full list.",
  ids=["p5545", "p5546", "p5547", "p5548", "p5549", "p5550", "p5551", "p5552"])
q("product_parts", "Complete bill of parts for the tilt tension cartridge TTC5?",
  ids=["p5553", "p5554", "p5555", "p5556", "p5557", "p5548"])
q("product_parts", "which part numbers does the synchro-tilt mechanism consume, every one of them",
  ids=["p5545", "p5546", "p5547", "p5548", "p5549", "p5550", "p5551", "p5552"])

# before_after
q("before_after", "On GSX6, which steps feed directly into fitting the rod seal?",
  all=["Press guide bushing", "Insert piston rod"], none=["Charge nitrogen", "Crimp end cap"])
q("before_after", "Everything that has to be finished on GSX6 before the nitrogen charge can start?",
  all=["Clamp outer tube", "Press guide bushing", "Insert piston rod", "Fit rod seal"],
  none=["Crimp end cap", "Stroke test"])
q("before_after", "GSX6: what is the next operation once the end cap is crimped?", all=["Stroke test"],
  none=["Charge nitrogen", "Fit rod seal"])
q("before_after", "Is it true that on SYM3 op 40 has to wait for op 20?", yes=False)
q("before_after", "Confirm all operations that must be complete on SYM3 before the lock lever is fitted.",
  all=["Load base plate", "Press pivot bushings", "Mount seat carrier", "Insert torsion spring", "Fit tension knob"],
  none=["Apply serial label", "Function check"])
q("before_after", "Which SYM3 operations can start straight after op 10 is done?",
  all=["Press pivot bushings", "Insert torsion spring"], none=["Fit lock lever", "Function check"])
q("before_after", "On TTC5, what comes right after the thrust washers go in?", all=["Thread adjuster screw"],
  none=["Close cartridge cover", "Turning torque check"])

# times
q("times", "Total assembly time for one GSX6?", pattern=r"\b400\b")
q("times", "How long does charging the nitrogen take on GSX6?", pattern=r"\b120\b|\b2 ?min")
q("times", "Confirm the time of step 7 on GSX6.", pattern=r"\b90\b|1\.5 ?min")
q("times", "GSX6 step 2, how many seconds?", pattern=r"\b35\b")
q("times", "what's the summed time of the SYM3 routing", pattern=r"\b310\b")
q("times", "How long is the torsion spring insertion on SYM3?", pattern=r"\b60\b|\b1 ?min")
q("times", "Time allowed for sticking on the serial label, SYM3?", pattern=r"\b10 ?(s\b|sec)")

# counts
q("counts", "How many steps does the GSX6 routing have?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of operations on SYM3?", pattern=r"\b8\b|\beight\b")
q("counts", "Count the steps in the TTC5 instruction for me.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools are used on SYM3?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers go into GSX6?", pattern=r"\b5\b|\bfive\b")
q("counts", "how many tools does TTC5 need in all", pattern=r"\b6\b|\bsix\b")

# products_using
q("products_using", "Which products use the arbor press?", all=["GSX6", "SYM3"], none=["TTC5"])
q("products_using", "Which assemblies need a torque driver?", all=["SYM3", "TTC5"], none=["GSX6"])
q("products_using", "Where else is the spring compressor used, which products?", all=["SYM3", "TTC5"], none=["GSX6"])
q("products_using", "Which products are the M8 screws p5548 fitted to?", all=["SYM3", "TTC5"], none=["GSX6"])
q("products_using", "Is the force test rig used on any product other than GSX6?", yes=False)
q("products_using", "What products call for a hex key?", all=["TTC5"], none=["GSX6", "SYM3"])

# loose_step
q("loose_step", "On GSX6, what tool do they use when the cylinder gets filled with gas?", all=["charging station"])
q("loose_step", "GSX6, the bit where the seal gets pushed over the rod: which part goes in there?", ids=["p5543"])
q("loose_step", "SYM3 - when the big spring is squeezed and dropped into its pocket, what tool is that?",
  all=["spring compressor"])
q("loose_step", "Which part number is used at the sticker step on SYM3?", ids=["p5552"])
q("loose_step", "What tool closes up the TTC5 cover?", all=["torque driver"])
q("loose_step", "On TTC5, when the adjusting screw is turned in, which tool is used?", all=["hex key"])

# part_ref
q("part_ref", "What is p5549 used for?", all=["torsion spring"])
q("part_ref", "How many of p5546 go into one SYM3?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "How many M8 screws p5548 does one SYM3 take altogether?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "Which product and which step is p5541 fitted in?", all=["GSX6", "Press guide bushing"])
q("part_ref", "Confirm the quantity of p5556 in the TTC5.", pattern=r"\b2\b|\btwo\b")

# refuse
q("refuse", "How long does it take to build one TTC5 cartridge?", refuse=True)
q("refuse", "What torque are the TTC5 cover screws tightened to?", refuse=True)
q("refuse", "Who supplies the lip seal for GSX6?", refuse=True)
q("refuse", "What is the cycle time of the turning torque check on TTC5?", refuse=True)
q("refuse", "How many SYM3 mechanisms does the line build per shift?", refuse=True)
q("refuse", "What colour is the tension knob on SYM3?", refuse=True)
q("refuse", "Which grease is specified for the TTC5 spring seat?", refuse=True)
q("refuse", "What is the maximum extension force allowed at the GSX6 stroke test?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
