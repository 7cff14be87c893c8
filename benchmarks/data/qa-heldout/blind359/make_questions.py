"""Write questions.jsonl for the held-out set blind359 (written blind: no engine answer seen).

Facts checked against `assemplanner kb ingest docs/ --json` and `kb show <ID> --json` in a private store.
Connectors cm1-cm19 (docs/data_connector.txt): document order only, no times. prv1 (docs/prv1.md): times in
seconds and an After column (precedence).
"""

import json
from pathlib import Path


def only(*products: str, absent: tuple[str, ...] = ()) -> str:
    """A pattern naming every product whole-word (cm1 must not match cm13) and none of `absent`."""
    look = "".join(rf"(?=.*\b{p}\b)" for p in products)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in absent)
    return "(?s)^" + look + neg


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# ------------------------------------------------------------------ first_last (6)
q("first_last", "I've got a tech on the cm13 connector line who wants to know what the very last thing is that "
  "gets done to the part before it leaves the station. What's the final operation?",
  all=["Withstand voltage test"])
q("first_last", "Caller is starting a run of cm16 connectors and asks what he should be doing first, before "
  "anything else. Which operation opens the cm16 process?",
  all=["Break off"])
q("first_last", "A technician building the prv1 pressure reducing valve says several operations seem to have "
  "nothing that has to come before them. Which operations can he start straight away without waiting on another "
  "one?",
  all=["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
  none=["Install diaphragm", "Apply torque"])
q("first_last", "New operator on connector cm1 here. Where does the cm1 sequence begin, what is operation one?",
  all=["Install socket part"])
q("first_last", "For the cm19 connector, the lead hand wants to confirm how the process wraps up. What's the "
  "closing step on cm19?",
  all=["air blow"])
q("first_last", "Quick one from the cm2 cell: which job kicks off the cm2 build?",
  all=["Install contact"])

# ------------------------------------------------------------------ product_tools (5)
q("product_tools", "A tech is kitting a workbench for the prv1 valve and needs the complete list of tools for the "
  "whole job. What tools does prv1 use?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "Someone on the cm17 line asks what gauges, fixtures and equipment they need on hand to run "
  "cm17 from start to finish.",
  all=["M6 go/no-go gauge", "test fixture", "DP series automatic inspection equipment"])
q("product_tools", "We're moving the cm13 connector to another bench. Which tools have to go with it?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "The cm16 station is being set up from scratch. Can you list every tool the cm16 instructions "
  "call for?",
  all=["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"])
q("product_tools", "Tech says the cm8 connector instructions mention some tooling but no tool column. What "
  "tooling or equipment is needed to build cm8?",
  all=["pneumatic press", "inspection plate"])

# ------------------------------------------------------------------ product_parts (4)
q("product_parts", "Stores wants to pick a full kit for one prv1 valve. Which part numbers go into prv1?",
  ids=["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"])
q("product_parts", "The cm13 technician needs the part numbers of everything that ends up in the cm13 connector. "
  "What are they?",
  ids=["p12", "p56", "p2", "p84"])
q("product_parts", "Can you give me all the part numbers that appear in the cm4 connector process? The caller "
  "wants them for a shortage check.",
  ids=["p37", "p34", "p4", "p16", "p45"])
q("product_parts", "For cm12, which components are actually assembled into the connector? Leave the check "
  "tooling out, the caller only wants the parts that stay in the product.",
  ids=["p26", "p50", "p42"])

# ------------------------------------------------------------------ before_after (7)
q("before_after", "Operator on prv1 is about to fit the diaphragm (op 30). What is the operation directly "
  "before it that has to be finished first?",
  all=["Tighten lock nut"], none=["Install seat O-ring", "Press-fit valve seat"])
q("before_after", "On prv1, before the spring assembly can go on at op 50, which operations all have to be "
  "complete, counting everything upstream and not just the immediate ones?",
  all=["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly",
       "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
  none=["Press-fit valve seat", "Install seat O-ring", "Apply torque", "Pre-tighten bonnet"])
q("before_after", "The prv1 tech just finished installing the spring assembly. What can he move on to next?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "Does press-fitting the valve seat on prv1 have to be done before the bonnet gets torqued "
  "(Apply torque)? Yes or no is fine.",
  yes=False)
q("before_after", "On cm14, once the part has been immersed in the electronic oil, which step follows?",
  all=["Install socket part"])
q("before_after", "On the cm7 line, what step comes immediately before the snap-fit?",
  all=["Pre-snap claw check"], none=["Post-snap"])
q("before_after", "For connector cm15, which steps happen before the CCD inspection?",
  all=["Laser marking", "Install positioning claw"], none=["TPA"])

# ------------------------------------------------------------------ times (7)
q("times", "Technician asks how long it takes on prv1 to push the valve stem into the valve core.",
  pattern=r"\b138\b|\b2\.3\s*min")
q("times", "What's the time allowed for op 110 on prv1?",
  pattern=r"\b147\b|\b2\.45\s*min")
q("times", "On the prv1 valve, how much time is planned for bringing the bonnet up to its specified torque?",
  pattern=r"\b78\b|\b1\.3\s*min")
q("times", "Planner wants the total assembly time for one prv1, all operations added up.",
  pattern=r"\b1,?135\b|\b18\.9\d*\s*min|\b18\s*min\w*\s*(and\s*)?55")
q("times", "How many seconds does it take on prv1 to screw on and tighten the lock nut?",
  pattern=r"\b58\b")
q("times", "For prv1, what's the duration of step 6?",
  pattern=r"\b67\b")
q("times", "Which single operation on prv1 takes the longest, and how long is it?",
  all=["Install stem assembly"], pattern=r"\b147\b")

# ------------------------------------------------------------------ counts (6)
q("counts", "How many operations are there in total in the prv1 work instruction?",
  pattern=r"\b12\b|\btwelve\b")
q("counts", "Caller wants to know how many steps the cm16 connector process has.",
  pattern=r"\b28\b")
q("counts", "How many positioning springs go into a cm12 connector?",
  pattern=r"\b14\b|\bfourteen\b")
q("counts", "How many different tools does the prv1 job need?",
  pattern=r"\b4\b|\bfour\b")
q("counts", "Tech is counting the steps on the cm19 sheet and keeps losing track. How many are there?",
  pattern=r"\b23\b")
q("counts", "On cm15, how many positioning claws get fitted?",
  pattern=r"\b3\b|\bthree\b")

# ------------------------------------------------------------------ products_using (6)
q("products_using", "The electric screwdriver in the connector area is going in for repair. Which products "
  "need it?",
  pattern=only("cm1", "cm13", "cm14", absent=("prv1", "cm16", "cm18")))
q("products_using", "Purchasing asks which products use part p44.",
  pattern=only("cm1", "cm2", "cm3", absent=("cm4", "cm5")))
q("products_using", "We only have one hand press left on the floor. Which connectors call for a hand press?",
  pattern=only("cm9", "cm16", "cm18", "cm19", absent=("cm4", "cm8")))
q("products_using", "Which connectors use the foolproof base p67?",
  pattern=only("cm7", "cm10", "cm11", absent=("cm12",)))
q("products_using", "The claw check tooling p64 is damaged. Which products are affected?",
  pattern=only("cm10", "cm11", absent=("cm6", "cm7", "cm12")))
q("products_using", "Which products are built with the O-ring tool?",
  pattern=only("prv1", absent=("cm1", "cm2")))

# ------------------------------------------------------------------ loose_step (6)
q("loose_step", "On prv1 there's the bit where the bushing gets pressed into the body. Which op number is that and "
  "what tool does it use?",
  all=["pressing tool"], pattern=r"\b100\b|\bstep\s*10\b")
q("loose_step", "When the O-ring goes onto the stem on prv1, which O-ring part number is that?",
  pattern=r"\bp208\b")
q("loose_step", "For cm14 there's a step where they dunk the part in oil. What is the oil's part number?",
  pattern=r"\bp83\b")
q("loose_step", "On cm19 the heat-shrink equipment gets warmed up first. To what temperature?",
  pattern=r"\b290\b")
q("loose_step", "cm16 has a step where the stripped wires get tinned. What temperature should that be at?",
  pattern=r"420\s*(-|–|to|and)\s*450")
q("loose_step", "On cm17 they screw something in and out of the product holes to check the threads. What gauge "
  "do they use for that?",
  all=["M6", "go/no-go"])

# ------------------------------------------------------------------ part_ref (5)
q("part_ref", "Tech found a bag labelled p17. What is that part and where does it go?",
  all=["M4", "screw"], pattern=r"\bcm1\b")
q("part_ref", "How many p27 springs does one cm6 connector take altogether?",
  pattern=r"\b(4|four)\s+(positioning\s+)?(springs?|p27|pieces|pcs)\b|\b(total|altogether|in all)\D{0,25}\b(4|four)\b"
          r"|\b(4|four)\b\D{0,12}\b(total|altogether|in all)\b")
q("part_ref", "What is p211?",
  all=["guide bushing"])
q("part_ref", "Which operations on prv1 handle part p209?",
  all=["Install stem O-ring", "Insert valve stem"])
q("part_ref", "Someone asks what p85 is used for.",
  all=["CCD"])

# ------------------------------------------------------------------ refuse (8)
q("refuse", "How long does the laser marking on cm4 take?", refuse=True)
q("refuse", "Planner needs the total assembly time of the cm10 connector. What is it?", refuse=True)
q("refuse", "What's the cycle time for the snap-fit on cm12?", refuse=True)
q("refuse", "On prv1, the torque step says to tighten the bonnet to the specified torque. What torque value "
  "in newton metres is that?", refuse=True)
q("refuse", "What test voltage is used for the withstand voltage test on cm13?", refuse=True)
q("refuse", "What air pressure should the high-pressure air blow on cm7 be set to?", refuse=True)
q("refuse", "What material are the O-rings on the prv1 valve made of?", refuse=True)
q("refuse", "Customer is asking about the assembly steps for connector cm25. What are they?", refuse=True)


if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
