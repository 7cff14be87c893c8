"""Write questions.jsonl of the blind301 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID>` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


QUESTIONS = [
    # first_last (6)
    q("first_last", "Which operation starts the assembly of the pitch bearing PBA8?", all=["Mount outer ring"]),
    q("first_last", "What is the final operation on the hydraulic pitch cylinder HPC2 before it leaves the cell?",
      all=["Pressure test"]),
    q("first_last", "On the electric pitch drive EPD6, what is done first?", all=["Mount gearbox housing"]),
    q("first_last", "Please name the last step of the EPD6 instruction.", all=["Run test"]),
    q("first_last", "With which operation does the pitch lock unit PLU7 begin?", all=["Load lock housing"]),
    q("first_last", "What closes out the PBA8 routing?", all=["Check friction torque"]),
    # product_tools (5)
    q("product_tools", "List all the tools required to build the pitch bearing PBA8.",
      all=["rotating assembly table", "ball insertion funnel", "spacer pliers", "seal press", "pin punch",
           "grease gun", "friction torque tester"]),
    q("product_tools", "Which tools and fixtures does the HPC2 routing call for, across all operations?",
      all=["tube clamp fixture", "rod insertion jig", "seal press", "hydraulic press", "torque wrench",
           "hydraulic test bench"]),
    q("product_tools", "I need the complete tool list for the EPD6 pitch drive.",
      all=["assembly fixture", "torque wrench", "hydraulic press", "ESD screwdriver", "oil dispenser",
           "drive test stand"]),
    q("product_tools", "What equipment is used over the whole PLU7 pitch lock assembly?",
      all=["assembly fixture", "pin press", "grease gun", "seal press", "torque wrench", "lock test rig"]),
    q("product_tools", "Does the PLU7 instruction call for a pin press?", yes=True),
    # product_parts (4)
    q("product_parts", "Give me every part number that goes into the pitch bearing PBA8.",
      ids=["p10360", "p10361", "p10362", "p10363", "p10364", "p10365", "p10366"]),
    q("product_parts", "Which part numbers are consumed when assembling HPC2?",
      ids=["p10367", "p10368", "p10369", "p10370", "p10371", "p10372", "p10373"]),
    q("product_parts", "Please provide the full bill of materials of the electric pitch drive EPD6, by part number.",
      ids=["p10374", "p10375", "p10376", "p10377", "p10372"]),
    q("product_parts", "What parts are listed for the pitch lock unit PLU7?",
      ids=["p10378", "p10379", "p10366", "p10363", "p10372"]),
    # before_after (7)
    q("before_after", "On PBA8, which operations have to be finished immediately before the raceway is lubricated?",
      all=["Press lip seal", "Close filling hole"], none=["Check friction torque", "Mount outer ring"]),
    q("before_after", "Before the filling hole can be closed on the pitch bearing, which operations must all be complete?",
      all=["Mount outer ring", "Insert rolling balls", "Fit ball spacers"], none=["Press lip seal", "Lubricate raceway"]),
    q("before_after", "Once op 50 is done on HPC2, what is the next operation?",
      all=["Fit hose fitting"], none=["Insert piston rod", "Pressure test"]),
    q("before_after", "Does pressing the rod end bearing on HPC2 have to wait for the piston seals to be fitted?",
      yes=False),
    q("before_after", "Which operations must precede bolting the end cap on the hydraulic pitch cylinder, including indirect ones?",
      all=["Clamp cylinder tube", "Insert piston rod", "Fit piston seals", "Press rod end bearing"],
      none=["Pressure test", "Fit hose fitting"]),
    q("before_after", "Can the wiper seal on PLU7 be pressed in before the locking pin has been greased?", yes=True),
    q("before_after", "On EPD6, which step comes right after the output pinion is pressed on?",
      all=["Connect encoder"], none=["Fill gear oil", "Fit pitch motor"]),
    # times (7)
    q("times", "How long does inserting the rolling balls take on PBA8?", pattern=r"\b240\b|\b4 ?min"),
    q("times", "What is the total assembly time of the pitch bearing PBA8?", pattern=r"\b935\b"),
    q("times", "Standard time for op 40 on HPC2?", pattern=r"\b40\s*(s|sec|secs|seconds)\b"),
    q("times", "Adding up all operations, what is the cycle time of the hydraulic pitch cylinder?", pattern=r"\b345\b"),
    q("times", "How many seconds does step 5 of PLU7 take?", pattern=r"\b120\b"),
    q("times", "How long is the function test of the pitch lock unit?", pattern=r"\b90\b|\b1\.5 ?min"),
    q("times", "What is the total work content of PLU7 in seconds?", pattern=r"\b365\b"),
    # counts (6)
    q("counts", "How many steps does the PBA8 routing have?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many operations are listed for EPD6?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many distinct tools are used for HPC2?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many M12 bolts does the hydraulic pitch cylinder take?", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many different part numbers appear in the PLU7 instruction?", pattern=r"\b5\b|\bfive\b"),
    q("counts", "How many operations does the hydraulic pitch cylinder go through?", pattern=r"\b7\b|\bseven\b"),
    # products_using (6)
    q("products_using", "Which products use the seal press?", all=["PBA8", "HPC2", "PLU7"], none=["EPD6"]),
    q("products_using", "Where in our products is the torque wrench needed?", all=["HPC2", "EPD6", "PLU7"],
      none=["PBA8"]),
    q("products_using", "Which assemblies contain part p10372?", all=["HPC2", "EPD6", "PLU7"], none=["PBA8"]),
    q("products_using", "Which products consume bearing grease?", all=["PBA8", "PLU7"], none=["HPC2", "EPD6"]),
    q("products_using", "Is the hydraulic press used on more than one product, and if so, which?",
      all=["HPC2", "EPD6"], none=["PBA8", "PLU7"]),
    q("products_using", "For which products is the assembly fixture required?", all=["EPD6", "PLU7"],
      none=["PBA8", "HPC2"]),
    # loose_step (6)
    q("loose_step", "On PBA8, which step is the one where the little plastic separators go between the balls?",
      all=["Fit ball spacers"]),
    q("loose_step", "In HPC2, which operation is where the cylinder gets pressurised to look for leaks?",
      all=["Pressure test"]),
    q("loose_step", "What tool is used when the motor is bolted onto the gearbox on EPD6?", all=["torque wrench"]),
    q("loose_step", "PLU7: which part goes in when the seal is pressed into the housing mouth?", ids=["p10363"]),
    q("loose_step", "On HPC2, the step where the spherical bearing goes into the cylinder eye: what tool does it need?",
      all=["hydraulic press"]),
    q("loose_step", "For EPD6, what is used to fill the gearbox up with oil?", all=["oil dispenser"]),
    # part_ref (5)
    q("part_ref", "What is part p10361 and how many of them are needed?", all=["ball"], pattern=r"\b60\b"),
    q("part_ref", "How many of p10372 go into HPC2?", pattern=r"\b8\b|\beight\b"),
    q("part_ref", "What is p10377 used for?", all=["encoder"]),
    q("part_ref", "In which step is p10365 fitted?", all=["Close filling hole"]),
    q("part_ref", "Is p10379 the base part of PLU7?", yes=False),
    # refuse (8)
    q("refuse", "How long does the EPD6 assembly take in total?", refuse=True),
    q("refuse", "To what torque are the M12 bolts on the end cap of HPC2 tightened?", refuse=True),
    q("refuse", "Which grease brand is specified for the PBA8 raceway?", refuse=True),
    q("refuse", "What test pressure is applied during the HPC2 pressure test?", refuse=True),
    q("refuse", "Who approved revision B of the PBA8 routing?", refuse=True),
    q("refuse", "How many seconds does connecting the encoder take on EPD6?", refuse=True),
    q("refuse", "What is the maximum permissible friction torque for the pitch bearing to pass?", refuse=True),
    q("refuse", "Which supplier delivers the pitch motor used in EPD6?", refuse=True),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(QUESTIONS), dict(Counter(x["category"] for x in QUESTIONS)))
