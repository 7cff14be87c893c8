"""Write questions.jsonl of the blind585 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(yes, no):
    """Whole-word pattern: every product in `yes` named, none in `no`."""
    ahead = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    not_ahead = "".join(rf"(?!.*\b{p}\b)" for p in no)
    return {"pattern": rf"(?s)^{ahead}{not_ahead}"}


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "Name the operation that opens the routing for the amplifier knob shaft AKS5.", all=["Load shaft blank"])
q("first_last", "What's the last thing done on an AKS5 before it leaves the station?", all=["Torque check"])
q("first_last", "On DKS2, which step do we start with?", all=["Seat shaft in fixture"])
q("first_last", "State the final operation in the knurled knob shaft DKS2 instruction.", all=["Rotation check"])
q("first_last", "Speaker grille clip SGC8 - what is step one?", all=["Load clip body"])
q("first_last", "Which operation closes out the GRC4 grille corner clip?", all=["Visual inspection"])

# product_tools (5)
q("product_tools", "List every tool an operator needs to build AKS5.",
  all=["collet fixture", "knurling tool", "arbor press", "torque driver", "nut driver", "grease syringe", "torque gauge"])
q("product_tools", "Which tools turn up anywhere in the DKS2 work instruction?",
  all=["collet fixture", "arbor press", "E-clip applicator", "spring tweezers", "nut driver", "torque gauge"])
q("product_tools", "Name all the equipment used on the speaker grille clip line (SGC8).",
  all=["clip nest", "tab press", "bumper tool", "crimping pliers", "torque driver", "pull tester"])
q("product_tools", "What tooling does the grille corner clip GRC4 call for, start to finish?",
  all=["clip nest", "tab press", "bumper tool", "torque driver", "label printer", "inspection lamp"])
q("product_tools", "State the tool for operation 40 on the knob shaft AKS5.", all=["torque driver"])

# product_parts (4)
q("product_parts", "Give me all the part numbers that go into an AKS5.",
  ids=["p15100", "p15101", "p15102", "p15103", "p15104", "p15105", "p15106"])
q("product_parts", "Which parts make up the knurled knob shaft DKS2? Include the part numbers.",
  ids=["p15107", "p15101", "p15108", "p15109", "p15110", "p15111", "p15104", "p15105"])
q("product_parts", "List the bill of materials for SGC8 by part number.",
  ids=["p15112", "p15113", "p15114", "p15115", "p15116"])
q("product_parts", "What components are consumed building one GRC4?",
  ids=["p15117", "p15118", "p15114", "p15115", "p15119"])

# before_after (7)
q("before_after", "On SGC8, which operations have to be finished immediately before the mounting screw is attached?",
  all=["Fit rubber bumper", "Crimp tabs"], none=["Pull-off test"])
q("before_after", "After the shaft tip is knurled on AKS5, what's the next operation?",
  all=["Fit shaft coupler"], none=["Press panel bushing", "Torque check"])
q("before_after", "Name everything that must be done, directly or indirectly, before the knob insert is mounted on DKS2.",
  all=["Seat shaft in fixture", "Press panel bushing", "Fit E-clip", "Insert detent spring"],
  none=["Thread hex nut", "Rotation check"])
q("before_after", "Which step comes straight after fitting the rubber bumpers on GRC4?",
  all=["Drive mounting screws"], none=["Press grille studs", "Visual inspection"])
q("before_after", "Does Crimp tabs on SGC8 have to wait for the rubber bumper to be fitted?", yes=False)
q("before_after", "Can the panel bushing be pressed on AKS5 before the shaft tip has been knurled?", yes=True)
q("before_after", "What has to be done on DKS2 before the E-clip goes on?",
  all=["Seat shaft in fixture"], none=["Press panel bushing", "Insert detent spring", "Mount knob insert"])

# times (7)
q("times", "How long is operation 20 on AKS5?", pattern=r"\b90\b|\b1\.5 min")
q("times", "State the time allowed for step 2 of the speaker grille clip SGC8.", pattern=r"\b40\b")
q("times", "How much time does driving the screws take on GRC4?", pattern=r"\b90\b|\b1\.5 min")
q("times", "On the amp knob shaft, how long should greasing the bushing take?", pattern=r"\b15\b|\b0\.25 min")
q("times", "What's the total assembly time for one AKS5?", pattern=r"\b390\b|\b6\.5 min")
q("times", "Add up the step times for the grille corner clip GRC4. What do you get?", pattern=r"\b260\b|\b4 min(ute)?s? (and )?20\b")
q("times", "State the total work content of SGC8.", pattern=r"\b195\b|\b3\.25 min")

# counts (6)
q("counts", "How many operations are on the AKS5 routing sheet?", pattern=r"\b7\b|\bseven\b")
q("counts", "Count the steps in the GRC4 work instruction.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does DKS2 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers are listed for AKS5?", pattern=r"\b7\b|\bseven\b")
q("counts", "Speaker grille clip SGC8: how many steps in total?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many separate parts go into the knurled knob shaft DKS2?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Which products use a torque driver?", **products(["AKS5", "SGC8", "GRC4"], ["DKS2"]))
q("products_using", "Name the products that need the arbor press.", **products(["AKS5", "DKS2"], ["SGC8", "GRC4"]))
q("products_using", "Which assemblies is part p15114 fitted to?", **products(["SGC8", "GRC4"], ["AKS5", "DKS2"]))
q("products_using", "In which products does the panel bushing appear?", **products(["AKS5", "DKS2"], ["SGC8", "GRC4"]))
q("products_using", "Which products get loaded in the clip nest?", **products(["SGC8", "GRC4"], ["AKS5", "DKS2"]))
q("products_using", "Where is hex nut p15105 used - which products?", **products(["AKS5", "DKS2"], ["SGC8", "GRC4"]))

# loose_step (6)
q("loose_step", "On SGC8, which operation is the one where the ends of the spring tabs get bent over the body?",
  all=["Crimp tabs"])
q("loose_step", "In DKS2, which step puts the little spring and ball into the bushing, and with what tool?",
  all=["Insert detent spring", "spring tweezers"])
q("loose_step", "Which AKS5 operation is where the grease gets squirted into the bushing bore?", all=["Grease bushing"])
q("loose_step", "GRC4: which step is the one where the sticker goes on, and what tool do they use?",
  all=["Apply batch label", "label printer"])
q("loose_step", "Name the SGC8 step where the clip is yanked off the test baffle.", all=["Pull-off test"])
q("loose_step", "Which step on the amplifier knob shaft rolls the grip pattern onto the end, and what tool does it use?",
  all=["Knurl shaft tip", "knurling tool"])

# part_ref (5)
q("part_ref", "What is p15106 for?", all=["damping grease"])
q("part_ref", "How many of p15118 go into one GRC4?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "State the number of p15103 screws fitted on AKS5.", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step on DKS2 uses part p15108?", all=["Fit E-clip"])
q("part_ref", "What is part p15117?", all=["corner bracket"])

# refuse (8): nothing in the documents answers these
q("refuse", "How long does it take to assemble one DKS2 in total?", refuse=True)
q("refuse", "How long is the rotation check on the knurled knob shaft DKS2?", refuse=True)
q("refuse", "What torque setting is the torque driver set to for the SGC8 mounting screw?", refuse=True)
q("refuse", "What pull-off force must an SGC8 clip withstand in the pull-off test?", refuse=True)
q("refuse", "Which grade or brand of damping grease does AKS5 specify?", refuse=True)
q("refuse", "What material is the GRC4 corner bracket made from?", refuse=True)
q("refuse", "Who supplies the spring tabs for the speaker grille clip?", refuse=True)
q("refuse", "What is the first operation for the treble knob shaft TKS1?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
