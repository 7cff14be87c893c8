"""Write questions.jsonl of the blind116 held-out set (run from this folder)."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def uses(yes, no):
    """Every product in yes named as a whole word, none of no."""
    return {"pattern": "(?s)" + "".join(r"(?=.*\b%s\b)" % p for p in yes), "none": no}


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "What's the very first thing done when building the bed frame bracket BFB8?", all=["Clamp bracket plate"])
q("first_last", "The customer wants to know which operation finishes off RCM3.", all=["Cycle test"])
q("first_last", "first op on the wardrobe lift WLM2?", all=["Mount wall bracket"])
q("first_last", "They ask what the last step on the table leg plate TLP5 is.", all=["Final inspection"])
q("first_last", "Where does the recliner mechanism RCM3 assembly start?", all=["Place base frame"])
q("first_last", "What is the closing operation for WLM2?", all=["Function check"])

# product_tools (5)
q("product_tools", "Which tools does a worker need for the whole BFB8 bracket?",
  all=["bracket jig", "arbor press", "snap fixture", "insert setter", "torque driver", "pad applicator", "load test rig"])
q("product_tools", "The customer is asking for the full tool list for recliner mechanism RCM3.",
  all=["recliner nest", "rivet press", "bracket pliers", "spring compressor", "torque driver", "cable crimper", "snap fixture", "cycle test rig"])
q("product_tools", "what equipment is used across all of WLM2?",
  all=["holding fixture", "rivet press", "spring hook", "rubber mallet", "electric screwdriver", "spring scale"])
q("product_tools", "Can you list every tool on the TLP5 leg plate line?",
  all=["plate fixture", "arbor press", "spot welder", "leveller wrench", "torque driver", "pad applicator", "flatness gauge"])
q("product_tools", "They'd like to know what tools go into putting the wardrobe lift mechanism together.",
  all=["holding fixture", "rivet press", "spring hook", "rubber mallet", "electric screwdriver", "spring scale"])

# product_parts (4)
q("product_parts", "Which parts make up the bed frame bracket BFB8?", ids=["p1901", "p1902", "p1903", "p1904", "p1905", "p1906", "p1907"])
q("product_parts", "The customer wants the complete parts list for RCM3.", ids=["p1911", "p1912", "p1913", "p1914", "p1915", "p1916", "p1917", "p1918", "p1919"])
q("product_parts", "what components go into WLM2?", ids=["p1913", "p1921", "p1922", "p1923", "p1924", "p1925", "p1926", "p1927"])
q("product_parts", "List all the parts needed for one table leg plate TLP5.", ids=["p1905", "p1931", "p1932", "p1933", "p1934", "p1935"])

# before_after (7)
q("before_after", "On BFB8, what has to be finished before the corner block gets bolted on?",
  all=["Fit rail clip", "Set threaded inserts"], none=["Apply felt pads", "Load test"])
q("before_after", "The customer asks what comes right after the threaded inserts are set on BFB8.",
  all=["Bolt corner block"], none=["Fit rail clip", "Load test"])
q("before_after", "For RCM3, which operations must be done before the seat plate can be attached?",
  all=["Fit footrest bracket", "Mount gas spring"], none=["Connect release cable", "Cycle test"])
q("before_after", "On the recliner, what does op 60 directly follow?",
  all=["Attach seat plate"], none=["Fit release lever", "Cycle test"])
q("before_after", "TLP5: what must be done before the plate is bolted to the gusset?",
  all=["Weld gusset", "Fit leveller foot"], none=["Apply rubber pad", "Final inspection"])
q("before_after", "Before the rail clip can go on the BFB8 bracket, what needs doing first?",
  all=["Clamp bracket plate", "Press hook pins"], none=["Set threaded inserts", "Bolt corner block"])
q("before_after", "They want to know whether on TLP5 the leveller foot has to go in before the rubber pad is applied.", yes=True)
q("before_after", "For the wardrobe lift WLM2, which step comes after the hanging rail is fitted?",
  all=["Attach pull handle"], none=["Hook counterweight spring", "Mount wall bracket"])

# times (7)
q("times", "How long does step 4 of BFB8 take?", pattern=r"\b90\b|\b1\.5 min")
q("times", "What's the total assembly time for the bed frame bracket?", pattern=r"\b390\b")
q("times", "The customer asks how many seconds riveting the linkage arms takes on RCM3.", pattern=r"\b60\b")
q("times", "What is the total work content of RCM3?", pattern=r"\b340\b")
q("times", "How long is the spot welding of the gusset on TLP5?", pattern=r"\b120\b|\b2 min")
q("times", "They ask how long one table leg plate takes to assemble in total.", pattern=r"\b420\b|\b7 min")
q("times", "On BFB8, how long does the bit where the corner block is bolted on take?", pattern=r"\b120\b|\b2 min")

# counts (6)
q("counts", "How many steps does RCM3 have?", pattern=r"\b8\b|\beight\b")
q("counts", "how many operations in the WLM2 wardrobe lift instructions?", pattern=r"\b7\b|\bseven\b")
q("counts", "The customer wants to know how many different parts go into TLP5.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct tools are used on BFB8?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different tools does WLM2 need?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many part types are in the RCM3 recliner mechanism?", pattern=r"\b9\b|\bnine\b")

# products_using (6)
q("products_using", "Which products use the torque driver?", **uses(["BFB8", "RCM3", "TLP5"], ["WLM2"]))
q("products_using", "The customer asks which assemblies need an arbor press.", **uses(["BFB8", "TLP5"], ["RCM3", "WLM2"]))
q("products_using", "where is the rivet press used?", **uses(["RCM3", "WLM2"], ["BFB8", "TLP5"]))
q("products_using", "Which products contain part p1913?", **uses(["RCM3", "WLM2"], ["BFB8", "TLP5"]))
q("products_using", "They want to know which products use the M6 hex bolts p1905.", **uses(["BFB8", "TLP5"], ["RCM3", "WLM2"]))
q("products_using", "Which products call for the snap fixture?", **uses(["BFB8", "RCM3"], ["TLP5", "WLM2"]))

# loose_step (6)
q("loose_step", "On BFB8, which step is the one where the little felt pads get stuck on the back?", all=["Apply felt pads"])
q("loose_step", "In RCM3, what tool is used for the part where the gas spring goes on?", all=["spring compressor"])
q("loose_step", "On WLM2, which step has the spring hooked in between the bracket and the arm?", all=["Hook counterweight spring"])
q("loose_step", "The customer asks what tool is used on TLP5 when the foot is screwed into the boss.", all=["leveller wrench"])
q("loose_step", "Which parts go in at the bit where the handle is screwed onto the wardrobe lift rail?", ids=["p1925", "p1926"])
q("loose_step", "On RCM3, what op number is the one where the release cable gets routed to the side arm?", pattern=r"\b60\b")

# part_ref (5)
q("part_ref", "What is p1915?", all=["gas spring"])
q("part_ref", "How many of part p1904 does one BFB8 need?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "The customer wants to know what p1924 is used for.", all=["hanging rail"])
q("part_ref", "How many p1917 are fitted per RCM3?", pattern=r"\b6\b|\bsix\b")
q("part_ref", "how many p1905 bolts go into a single TLP5?", pattern=r"\b4\b|\bfour\b")

# refuse (8)
q("refuse", "What torque should the hex bolts on the bed frame bracket be tightened to?", refuse=True)
q("refuse", "The customer asks what powder-coat colour the BFB8 bracket comes in.", refuse=True)
q("refuse", "How much does a recliner mechanism RCM3 cost?", refuse=True)
q("refuse", "What force rating does the gas spring in the recliner have?", refuse=True)
q("refuse", "How long does it take to fit the end caps on WLM2?", refuse=True)
q("refuse", "They want to know the maximum load the wardrobe lift can carry.", refuse=True)
q("refuse", "What welding current is used for the gusset on the table leg plate?", refuse=True)
q("refuse", "Who is the supplier of the rubber pads for TLP5?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for x in Q:
            f.write(json.dumps(x) + "\n")
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
