"""Write questions.jsonl of the blind391 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
Product answers use whole-word lookahead patterns plus `none` for products that must not be named.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("FKS3", "LCS5", "CLK7", "BLK2")


def products(*names):
    pat = "(?s)^" + "".join(rf"(?=.*\b{n}\b)" for n in names)
    return {"pattern": pat, "none": [p for p in PRODUCTS if p not in names]}


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


FKS3_TOOLS = ["switch fixture", "ESD tweezers", "spring hook", "wire crimper", "rivet press", "chain pliers",
              "continuity tester"]
LCS5_TOOLS = ["switch fixture", "ESD tweezers", "spring pliers", "wire crimper", "rivet press", "chain pliers",
              "pull test rig"]
CLK7_TOOLS = ["assembly fixture", "socket wrench", "ring nut wrench", "wire stripper", "wire crimper", "lux meter"]
BLK2_TOOLS = ["assembly fixture", "fish tape", "socket wrench", "ring nut wrench", "wire stripper", "wire crimper",
              "screwdriver", "lux meter"]

QUESTIONS = [
    # first_last
    q("first_last", "Which operation opens the assembly of the three-speed switch FKS3?", all=["Load switch housing"]),
    q("first_last", "What is the final operation performed on the LCS5 light switch?", all=["Cycle test"]),
    q("first_last", "On the CLK7 light kit, what is done first?", all=["Mount fitter plate"]),
    q("first_last", "Please name the concluding step of the BLK2 work instruction.", all=["Final light test"]),
    q("first_last", "With which operation does LCS5 assembly begin?", all=["Load housing"]),
    q("first_last", "What does the FKS3 routing finish with?", all=["Continuity test"]),
    # product_tools
    q("product_tools", "List every tool required to build FKS3.", all=FKS3_TOOLS),
    q("product_tools", "Which tools does the LCS5 process call for, across all of its steps?", all=LCS5_TOOLS),
    q("product_tools", "What tooling must be available at the station to assemble a CLK7 from start to finish?",
      all=CLK7_TOOLS),
    q("product_tools", "Give me the complete tool list for the three-arm kit BLK2.", all=BLK2_TOOLS),
    q("product_tools", "Is a screwdriver used anywhere in the CLK7 assembly?", yes=False),
    # product_parts
    q("product_parts", "Which part numbers make up the FKS3 switch? I need all of them.",
      ids=["p11860", "p11861", "p11862", "p11863", "p11864", "p11865", "p11866"]),
    q("product_parts", "Provide the full bill of materials for LCS5, by part number.",
      ids=["p11863", "p11864", "p11865", "p11866", "p11867", "p11868", "p11869"]),
    q("product_parts", "What parts are consumed when building one CLK7?",
      ids=["p11870", "p11871", "p11872", "p11873", "p11874", "p11875", "p11876", "p11877"]),
    q("product_parts", "Enumerate all components that go into BLK2.",
      ids=["p11870", "p11871", "p11872", "p11873", "p11876", "p11877", "p11878", "p11879"]),
    # before_after
    q("before_after", "In FKS3, which step comes directly before Attach pull chain?",
      all=["Rivet housing cover"], none=["Continuity test", "Load switch housing"]),
    q("before_after", "Which operations are the immediate prerequisites of riveting the housing cover on FKS3?",
      all=["Fit detent spring", "Crimp speed leads"], none=["Attach pull chain", "Continuity test"]),
    q("before_after", "On BLK2, what must be completed, directly or indirectly, before Splice hub wiring may start?",
      all=["Mount hub", "Pull arm wires", "Install candelabra sockets", "Mount pull chain switch"],
      none=["Fit plug connector", "Fit glass shades", "Final light test"]),
    q("before_after", "Which BLK2 operations have Install candelabra sockets as their direct predecessor?",
      all=["Splice hub wiring", "Fit glass shades"], none=["Final light test", "Fit plug connector"]),
    q("before_after", "Does Install lamp socket have to wait for Mount pull chain switch on CLK7?", yes=False),
    q("before_after", "For LCS5, what is the operation right after Crimp leads?",
      all=["Rivet cover"], none=["Attach pull chain", "Cycle test"]),
    q("before_after", "Which CLK7 operations depend on the splicing of the socket and switch leads, directly or "
      "further down the line?", all=["Fit plug connector", "Hang glass shade", "Light test"],
      none=["Mount fitter plate", "Install lamp socket", "Mount pull chain switch"]),
    # times
    q("times", "How long does step 4 of FKS3 take?", pattern=r"\b90\b|\b1\.5\s*min"),
    q("times", "What is the total assembly time of FKS3?", pattern=r"\b390\b|\b6\.5\s*min"),
    q("times", "How much time is allowed on LCS5 for the bit where the contact springs go in?", pattern=r"\b30\b"),
    q("times", "State the overall work content of LCS5 in seconds.", pattern=r"\b245\b"),
    q("times", "What is the duration of op 50 on BLK2?", pattern=r"\b120\b|\b2(\.0)?\s*min"),
    q("times", "What would it take in total, time-wise, to assemble one BLK2?", pattern=r"\b630\b|\b10\.5\s*min"),
    q("times", "Confirm: does fitting the glass shades on BLK2 take 1.5 minutes?", yes=True),
    # counts
    q("counts", "How many steps does the FKS3 routing have?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many operations make up the BLK2 work instruction?", pattern=r"\b8\b|\beight\b"),
    q("counts", "How many distinct tools are needed for CLK7?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "How many different part numbers go into LCS5?", pattern=r"\b7\b|\bseven\b"),
    q("counts", "How many hollow rivets are set on one FKS3?", pattern=r"\b2\b|\btwo\b"),
    q("counts", "What quantity of thumb screws does a single BLK2 need?", pattern=r"\b9\b|\bnine\b"),
    # products_using
    q("products_using", "Which products use the wire crimper?", **products("FKS3", "LCS5", "CLK7", "BLK2")),
    q("products_using", "On which products is the rivet press used?", **products("FKS3", "LCS5")),
    q("products_using", "Where is the lux meter needed? Name the products.", **products("CLK7", "BLK2")),
    q("products_using", "Which products contain the brass pull chain?", **products("FKS3", "LCS5")),
    q("products_using", "Identify every product in which wire nuts are fitted.", **products("CLK7", "BLK2")),
    q("products_using", "Which product needs a fish tape?", **products("BLK2")),
    # loose_step
    q("loose_step", "On FKS3, which step is the one where the little spring is clicked onto the cam?",
      all=["Fit detent spring"]),
    q("loose_step", "In LCS5, what's the operation where the chain gets hooked onto the lever?",
      all=["Attach pull chain"]),
    q("loose_step", "Which CLK7 step is about putting the glass on and doing up the thumb screws?",
      all=["Hang glass shade"]),
    q("loose_step", "On BLK2, which operation feeds the wires through the arms?", all=["Pull arm wires"]),
    q("loose_step", "What step of the LCS5 routing has the chain pulled ten times?", all=["Cycle test"]),
    q("loose_step", "Which tool does FKS3 use at the step where the chain is threaded through the bushing?",
      all=["chain pliers"]),
    # part_ref
    q("part_ref", "What is part p11862 used for?", all=["detent spring"], pattern=r"\bFKS3\b"),
    q("part_ref", "How many of p11869 does the LCS5 switch take?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "Which step installs p11879, and in which product?",
      all=["Install candelabra sockets"], pattern=r"\bBLK2\b"),
    q("part_ref", "What is p11875?", all=["lamp socket"], pattern=r"\bCLK7\b"),
    q("part_ref", "Is part p11870 used in BLK2 as well as in CLK7?", yes=True),
    # refuse
    q("refuse", "What tightening torque is specified for the ring nut on the CLK7 pull chain switch?", refuse=True),
    q("refuse", "How long does the light test on CLK7 take?", refuse=True),
    q("refuse", "Who supplies the brass pull chain?", refuse=True),
    q("refuse", "What wire gauge are the FKS3 speed leads?", refuse=True),
    q("refuse", "What minimum illuminance must the BLK2 final light test reach?", refuse=True),
    q("refuse", "What current is the LCS5 switch rated for?", refuse=True),
    q("refuse", "What is the first operation on the FKS4 switch?", refuse=True),
    q("refuse", "How many FKS3 switches are produced per shift?", refuse=True),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(QUESTIONS), dict(Counter(r["category"] for r in QUESTIONS)))
