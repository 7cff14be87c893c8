"""Write questions.jsonl of the blind197 held-out set (run from this folder): CSW3, BCK8, MSB5."""

import json
from pathlib import Path

C, B, M = r"\bCSW3\b", r"\bBCK8\b", r"\bMSB5\b"
Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "With which operation does the CSW3 keyless works routing begin?", all=["Clamp main plate"])
q("first_last", "What is the final operation before a CSW3 movement leaves the bench?", all=["Function check"])
q("first_last", "On the balance cock BCK8, what is done first?", all=["Mount balance cock"])
q("first_last", "Which operation closes out the BCK8 instruction?", all=["Inspect balance"])
q("first_last", "Where does one start when assembling the MSB5 mainspring barrel?", all=["Place barrel drum"])
q("first_last", "Kindly name the last step of the MSB5 barrel assembly.", all=["Check end-shake"])

# product_tools
q("product_tools", "List every tool needed at the bench for CSW3.",
  all=["movement holder", "brass tweezers", "screwdriver 0.8", "oiler", "stem holder", "crown tool"])
q("product_tools", "Which instruments does the balance cock BCK8 call for?",
  all=["movement holder", "jewelling press", "brass tweezers", "screwdriver 0.8", "loupe"])
q("product_tools", "What tooling must I lay out to build the mainspring barrel MSB5?",
  all=["barrel holder", "mainspring winder", "oiler", "brass tweezers", "barrel closing press", "screwdriver 0.8",
       "end-shake gauge"])
q("product_tools", "Is a jewelling press among the tools of the BCK8 balance cock?", yes=True)
q("product_tools", "Does the MSB5 barrel instruction use a movement holder anywhere?", yes=False)

# product_parts
q("product_parts", "Give me the complete parts list of CSW3 with part numbers.",
  ids=["p7560", "p7561", "p7562", "p7563", "p7564", "p7565", "p7566", "p7567", "p7568"])
q("product_parts", "Which components go into the balance cock BCK8?",
  ids=["p7570", "p7571", "p7572", "p7573", "p7574", "p7564", "p7575", "p7576"])
q("product_parts", "What parts are consumed in assembling one MSB5 barrel?",
  ids=["p7580", "p7581", "p7582", "p7583", "p7584", "p7585", "p7586"])
q("product_parts", "What is the base part of the mainspring barrel MSB5?", ids=["p7580"], all=["barrel drum"])

# before_after
q("before_after", "In CSW3, which operations have to be complete immediately before the winding stem is inserted?",
  all=["Fit setting lever", "Lubricate keyless works"], none=["Screw on crown", "Function check"])
q("before_after", "Everything that must already be done on CSW3 before the crown may be screwed on?",
  all=["Clamp main plate", "Insert winding pinion", "Fit setting lever", "Lubricate keyless works",
       "Insert winding stem"], none=["Function check"])
q("before_after", "For CSW3, must the setting lever be fitted before the keyless works are lubricated?", yes=False)
q("before_after", "Once the main plate of CSW3 is clamped, which operations may follow directly?",
  all=["Insert winding pinion", "Lubricate keyless works"], none=["Function check", "Screw on crown"])
q("before_after", "On MSB5, what must precede closing the barrel directly?",
  all=["Grease spring", "Insert arbor"], none=["Fit ratchet wheel", "Check end-shake"])
q("before_after", "In the BCK8 sequence, which operation comes just before the regulator index is fitted?",
  all=["Fit stud carrier"], none=["Attach balance", "Inspect balance"])
q("before_after", "Is the ratchet wheel of MSB5 only fitted after the barrel has been closed?", yes=True)

# times (seconds as stored)
q("times", "What is the total work content of the CSW3 routing?", pattern=r"\b350\b|5\s*min\w*\s*(and\s*)?50")
q("times", "How long is allowed for step 3 of CSW3?", pattern=r"\b60\s*s|\b1\s*min")
q("times", "What time is given for the CSW3 function check?", pattern=r"\b120\b|\b2\s*min")
q("times", "How much time does winding the mainspring into the MSB5 drum take?", pattern=r"\b90\b|1\.5\s*min")
q("times", "Sum of all operation times for the mainspring barrel MSB5?", pattern=r"\b305\b")
q("times", "Duration of MSB5 step 5, please.", pattern=r"\b25\b")
q("times", "How many seconds are planned for lubricating the keyless works on CSW3?", pattern=r"\b30\b")

# counts
q("counts", "How many operations does the CSW3 routing comprise?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct tools does BCK8 require?", pattern=r"\b5\b|\bfive\b")
q("counts", "Number of different tools used on the MSB5 barrel?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different parts are listed for CSW3?", pattern=r"\b9\b|\bnine\b")
q("counts", "How many separate part numbers appear in the BCK8 instruction?", pattern=r"\b8\b|\beight\b")
q("counts", "How many steps are there in the mainspring barrel MSB5 instruction?", pattern=r"\b7\b|\bseven\b")

# products_using
q("products_using", "Which products are assembled with the 0.8 mm screwdriver?", pattern=rf"(?=[\s\S]*{C})(?=[\s\S]*{B})(?=[\s\S]*{M})")
q("products_using", "On which products is a movement holder used?", pattern=rf"(?=[\s\S]*{C})(?=[\s\S]*{B})", none=["MSB5"])
q("products_using", "Which of our movements need the oiler?", pattern=rf"(?=[\s\S]*{C})(?=[\s\S]*{M})", none=["BCK8"])
q("products_using", "Where is the M0.8 screw p7564 used?", pattern=rf"(?=[\s\S]*{C})(?=[\s\S]*{B})", none=["MSB5"])
q("products_using", "Which product requires a jewelling press?", pattern=B, none=["CSW3", "MSB5"])
q("products_using", "Brass tweezers: which products call for them?", pattern=rf"(?=[\s\S]*{C})(?=[\s\S]*{B})(?=[\s\S]*{M})")

# loose_step
q("loose_step", "On CSW3, what tool is used where the crown gets screwed onto the stem?", all=["crown tool"])
q("loose_step", "For MSB5, which tool do I need when the spring is wound into the drum?", all=["mainspring winder"])
q("loose_step", "On BCK8, what part is fitted at the stage where the hairspring stud is pinned in the carrier?",
  ids=["p7576"], all=["balance wheel"])
q("loose_step", "How long does greasing the coils take on the MSB5 barrel?", pattern=r"\b40\b")
q("loose_step", "On CSW3, which part is used up when the drop of oil goes onto the pinion and clutch?", ids=["p7565"])
q("loose_step", "Which tool presses the upper jewel into the cock on BCK8?", all=["jewelling press"])

# part_ref
q("part_ref", "What is p7566?", all=["winding stem"])
q("part_ref", "How many of p7586 go into one MSB5 barrel?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which product is p7571 fitted to?", pattern=B)
q("part_ref", "What does part number p7584 designate?", all=["barrel cover"])
q("part_ref", "In which CSW3 operation is p7563 fitted?", all=["Fit setting lever"])

# refuse (no part ID)
q("refuse", "What tightening torque is specified for the MSB5 ratchet screws?", refuse=True)
q("refuse", "How long does the complete BCK8 balance cock assembly take?", refuse=True)
q("refuse", "What viscosity of oil is prescribed for the CSW3 keyless works?", refuse=True)
q("refuse", "What beat error tolerance applies at the BCK8 balance inspection?", refuse=True)
q("refuse", "What does one mainspring for MSB5 cost?", refuse=True)
q("refuse", "Which alloy is the MSB5 mainspring made of?", refuse=True)
q("refuse", "What material is the CSW3 crown gasket?", refuse=True)
q("refuse", "What end-shake value in millimetres is acceptable for the MSB5 arbor?", refuse=True)

if __name__ == "__main__":
    here = Path(__file__).resolve().parent
    with open(here / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    print(len(Q))
