"""Write questions.jsonl of the blind355 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Products are matched as whole words; product lists use look-ahead patterns so the order does not matter.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (6)
q("first_last", "Which operation opens the assembly routing of the troughing idler roller TIR7?",
  all=["Weld bearing housings"])
q("first_last", "What is the last operation carried out on the return idler roller RIR5?", all=["Spin test"])
q("first_last", "Please name the first operation of the PBS3 scraper routing.", all=["Weld mounting brackets"])
q("first_last", "With which operation is the secondary belt scraper SBS8 completed?",
  all=["Spray corrosion protection"])
q("first_last", "Where does the RIR5 assembly process begin?", pattern=r"cut(ting)? (the )?(return )?roller tube")
q("first_last", "Is the run-out test the final operation for TIR7?", yes=True)

# ---- product_tools (5)
q("product_tools", "List every tool required to assemble TIR7.",
  all=["MIG welding torch", "boring lathe", "spray gun", "shaft guide sleeve", "bearing press", "seal driver",
       "circlip pliers", "run-out gauge"])
q("product_tools", "Which tools and equipment does the RIR5 process call for, over all its steps?",
  all=["band saw", "MIG welding torch", "shaft guide sleeve", "bearing press", "ring spreader", "seal driver",
       "run-out gauge"])
q("product_tools", "For the primary belt scraper PBS3, what is the complete set of tools used?",
  all=["MIG welding torch", "carrier jig", "rubber mallet", "spring compressor", "torque wrench", "rivet gun",
       "feeler gauge"])
q("product_tools", "I need the tooling list for SBS8 - all of it, please.",
  all=["assembly jig", "carrier jig", "rubber mallet", "torque wrench", "straightedge", "spray gun"])
q("product_tools", "Does the SBS8 instruction call for a rivet gun at any step?", yes=False)

# ---- product_parts (4)
q("product_parts", "Give me the full parts list of TIR7 with part numbers.",
  ids=["p11260", "p11261", "p11262", "p11263", "p11264", "p11265"])
q("product_parts", "Which parts, by part number, go into the return idler roller RIR5?",
  ids=["p11267", "p11263", "p11269", "p11262", "p11268", "p11270"])
q("product_parts", "State all components consumed in the PBS3 assembly routing.",
  ids=["p11271", "p11276", "p11273", "p11272", "p11274", "p11275", "p11277"])
q("product_parts", "What part numbers are needed to build one SBS8 scraper?",
  ids=["p11278", "p11266", "p11279", "p11275"])

# ---- before_after (7)
q("before_after", "Once the bearing housings have been welded in on TIR7, which operations come next?",
  all=["Bore housings", "Prime tube"])
q("before_after", "What must be finished, directly or indirectly, before the circlips can be fitted on TIR7?",
  all=["Weld bearing housings", "Bore housings", "Prime tube", "Insert shaft", "Press bearings",
       "Fit labyrinth seals"], none=["Run-out test"])
q("before_after", "Which operations immediately precede Fit end caps in the RIR5 process?",
  all=["Press bearings", "Fit rubber rings"], none=["Spin test"])
q("before_after", "On RIR5, does fitting the rubber rings have to wait until the shaft has been inserted?", yes=False)
q("before_after", "List all operations that have to be completed before op 60 (Set blade pressure) on PBS3 may start.",
  all=["Weld mounting brackets", "Fit blade carrier", "Mount blade segments", "Install tensioner spring",
       "Bolt tensioner"], none=["Rivet ID plate", "Final inspection"])
q("before_after", "Which operation directly follows Mount blade segments on the PBS3 routing?",
  all=["Set blade pressure"], none=["Install tensioner spring"])
q("before_after", "In the SBS8 instruction, what is done just before the blade alignment check?",
  all=["Bolt blade holders"], none=["Spray corrosion protection"])

# ---- times (7)
q("times", "What is the standard time for boring the housings on TIR7?", pattern=r"\b150\b|\b2[.,]5 ?min")
q("times", "How long does step 1 of TIR7 take?", pattern=r"\b180\b|\b3 ?min")
q("times", "What is the total assembly time of TIR7 when all step times are added up?",
  pattern=r"\b705\b|\b11[.,]75 ?min")
q("times", "How many seconds are allotted to bolting the tensioner housing onto the bracket for PBS3?",
  pattern=r"\b75\b")
q("times", "Sum of all operation times for the PBS3 routing?", pattern=r"\b720\b|\b12 ?min")
q("times", "Is the bolting of the blade holders on SBS8 given four minutes?", yes=True,
  pattern=r"\b240\b|\b4 ?min|\bfour minutes\b")
q("times", "What is the total work content of the SBS8 scraper, in seconds?", pattern=r"\b810\b|\b13[.,]5 ?min")

# ---- counts (6)
q("counts", "How many operations are listed for RIR5?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many steps does the PBS3 routing contain?", pattern=r"\b8\b|\beight\b")
q("counts", "How many different tools are needed for TIR7?", pattern=r"\b8\b|\beight\b")
q("counts", "How many rubber rings are fitted on one RIR5 roller?", pattern=r"\b6\b|\bsix\b")
q("counts", "What quantity of M12 hex bolts does one SBS8 take?", pattern=r"\b12\b|\btwelve\b")
q("counts", "How many distinct part numbers appear in the SBS8 instruction?", pattern=r"\b4\b|\bfour\b")

# ---- products_using (6)
q("products_using", "Which products use the MIG welding torch?", pattern=prods("tir7", "rir5", "pbs3"), none=["SBS8"])
q("products_using", "Where is the torque wrench needed - on which products?", pattern=prods("pbs3", "sbs8"),
  none=["TIR7", "RIR5"])
q("products_using", "Which products contain part p11262?", pattern=prods("tir7", "rir5"), none=["PBS3", "SBS8"])
q("products_using", "Name the products whose assembly consumes M12 hex bolts.", pattern=prods("pbs3", "sbs8"),
  none=["TIR7", "RIR5"])
q("products_using", "Is a spray gun used anywhere? If so, for which products?", pattern=prods("tir7", "sbs8"),
  none=["RIR5", "PBS3"])
q("products_using", "Which of our products call for the carrier jig?", pattern=prods("pbs3", "sbs8"),
  none=["TIR7", "RIR5"])

# ---- loose_step (6)
q("loose_step", "On TIR7, what tool is used where the outside of the tube gets its coat of primer?",
  all=["spray gun"])
q("loose_step", "For RIR5, the bit where the rubber impact rings get stretched over the tube - which tool does that?",
  all=["ring spreader"])
q("loose_step", "On PBS3, what is the operation called where the identification plate is fixed to the mainframe, "
  "and how long does it take?", all=["Rivet ID plate"], pattern=r"\b30\b")
q("loose_step", "What's the name of the SBS8 step where the tungsten carbide blades are knocked into their holders?",
  all=["Insert carbide blades"])
q("loose_step", "How long is allowed on TIR7 for driving the greased seal in front of each bearing?",
  pattern=r"\b50\b")
q("loose_step", "Which step number of SBS8 is the check with a straightedge across the blade tips?",
  pattern=r"\b5\b|\bfifth\b")

# ---- part_ref (5)
q("part_ref", "What is part p11274, and in which product is it used?", all=["tensioner spring"],
  pattern=r"\bpbs3\b")
q("part_ref", "How many of p11268 are fitted per roller?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "Which operation on PBS3 consumes p11276?", all=["Weld mounting brackets"])
q("part_ref", "In which step of TIR7 is p11265 installed?", all=["Fit circlips"])
q("part_ref", "What is p11279 and how many of them does one SBS8 need?", all=["carbide blade"],
  pattern=r"\b6\b|\bsix\b")

# ---- refuse (8)
q("refuse", "How long does the bearing pressing step take on RIR5?", refuse=True)
q("refuse", "What tightening torque is specified for the bolts on SBS8?", refuse=True)
q("refuse", "Which grease type is specified for the TIR7 labyrinth seals?", refuse=True)
q("refuse", "Who supplies the polyurethane blade segments for PBS3?", refuse=True)
q("refuse", "What is the total assembly time of the return idler roller RIR5?", refuse=True)
q("refuse", "What Shore hardness do the RIR5 rubber rings have?", refuse=True)
q("refuse", "For which belt width is the PBS3 scraper designed?", refuse=True)
q("refuse", "How many TIR7 rollers are produced per shift?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
