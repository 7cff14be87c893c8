"""Write questions.jsonl for held-out set blind86 (docs: kb/prv1.md, the paper's data_connector.txt)."""
import json
from pathlib import Path


def has(*products):
    """A pattern that needs every product as a whole word (cm1 does not match cm13)."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


Q = [
    # first_last (connectors: document order)
    ("first_last", "What's the very first thing done on connector cm1?", {"all": ["socket part"]}),
    ("first_last", "cm13 - which operation closes out the process?", {"all": ["withstand voltage test"]}),
    ("first_last", "how does the cm16 routing start", {"all": ["break off"]}),
    ("first_last", "Last operation on cm14?", {"all": ["withstand voltage test"]}),
    ("first_last", "For cm2, what do operators begin with?", {"all": ["install contact"]}),
    ("first_last", "what's the final step in the cm19 sequence", {"all": ["air blow"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the station to build the whole prv1 valve?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "What equipment is used across cm13?", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "list the tools for connector cm4", {"all": ["press", "withstand voltage continuity tester"]}),
    ("product_tools", "What tooling does cm17 call for?",
     {"all": ["M6 go/no-go gauge", "DP series automatic inspection equipment", "test fixture"]}),
    ("product_tools", "tools needed for cm2?", {"all": ["automation equipment"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for the pressure reducing valve prv1.",
     {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
    ("product_parts", "Which part numbers show up in the cm1 process?",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "what parts go into cm13", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "All part numbers referenced for cm15, please.", {"ids": ["p28", "p24", "p1", "p85", "p49"]}),
    # before_after (prv1 only: the connectors store no predecessors)
    ("before_after", "On prv1, what has to be finished right before op 110 can start?",
     {"all": ["Insert valve stem", "Press-fit guide bushing"], "none": ["Install stem O-ring", "Tighten lock nut"]}),
    ("before_after", "Which operations can start as soon as the spring assembly is installed on prv1?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "Everything that must be done, directly or indirectly, before op 50 on prv1?",
     {"all": ["Install diaphragm", "Tighten lock nut", "Install stem assembly", "Insert valve stem",
              "Press-fit guide bushing", "Install stem O-ring", "Install spring seat"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "prv1: what does the diaphragm step wait on?",
     {"all": ["Tighten lock nut"], "none": ["Install spring assembly", "Pre-tighten bonnet"]}),
    ("before_after", "If the stem O-ring (op 80) is late on prv1, which later operations are held up all the way down the line?",
     {"all": ["Insert valve stem", "Install stem assembly", "Tighten lock nut", "Install diaphragm",
              "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
      "none": ["Press-fit valve seat", "Install spring seat", "Press-fit guide bushing"]}),
    ("before_after", "What's the direct predecessor of pressing the valve seat in on prv1?",
     {"all": ["Install seat O-ring"], "none": ["Install stem O-ring"]}),
    ("before_after", "which step comes directly after op 120 tighten lock nut in prv1",
     {"all": ["Install diaphragm"], "none": ["Install spring assembly", "Apply torque"]}),
    # times (prv1, seconds as stored)
    ("times", "How long is op 90 on prv1?", {"pattern": r"\b138\b|2\.3 ?min"}),
    ("times", "time for tightening the lock nut on the prv1 valve?", {"pattern": r"\b58\b"}),
    ("times", "What's the total assembly time for one prv1, all twelve operations added up?",
     {"pattern": r"\b1,?135\b|18\.9"}),
    ("times", "prv1 step 11 - how many seconds?", {"pattern": r"\b147\b"}),
    ("times", "How much time does fitting the diaphragm take in prv1?", {"pattern": r"\b71\b"}),
    ("times", "seating the spring seat on the pressure spring, how long on prv1?", {"pattern": r"\b94\b"}),
    ("times", "On prv1, pre-tightening plus torquing the bonnet, both times summed, how many seconds?", {"pattern": r"\b145\b"}),
    # counts
    ("counts", "How many operations does the prv1 routing have?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "number of steps in cm16?", {"pattern": r"\b28\b"}),
    ("counts", "How many positioning springs go into a cm12?", {"pattern": r"\b14\b"}),
    ("counts", "How many different tools does prv1 use?", {"pattern": r"\b4\b|four"}),
    ("counts", "cm1 has how many steps", {"pattern": r"\b9\b|nine"}),
    ("counts", "How many positioning claws are fitted on cm15?", {"pattern": r"\b3\b|three"}),
    # products_using
    ("products_using", "Which connectors are built with an electric screwdriver?", {"pattern": has("cm1", "cm13", "cm14")}),
    ("products_using", "Where do we use the hand press?", {"pattern": has("cm9", "cm16", "cm18", "cm19")}),
    ("products_using", "which products need the withstand voltage fixture", {"pattern": has("cm13", "cm14")}),
    ("products_using", "What products consume the M2x16 pan head screws?", {"pattern": has("cm13", "cm14")}),
    ("products_using", "Which products use the foolproof positioning post?", {"pattern": has("cm7", "cm10", "cm11")}),
    ("products_using", "Which products is the automation equipment used on?", {"pattern": has("cm2", "cm3")}),
    # loose_step
    ("loose_step", "On prv1, how long does pushing the guide bushing into the body take?", {"pattern": r"\b102\b"}),
    ("loose_step", "prv1: which tool for the bit where the bonnet gets torqued down?",
     {"all": ["thread tightening tool"]}),
    ("loose_step", "In cm14, what gets used for the oil dip?", {"pattern": r"electronic oil|\bp83\b"}),
    ("loose_step", "cm15: what device do they check the claws under?", {"all": ["CCD"]}),
    ("loose_step", "for cm13, what tool is used when the screws go in", {"all": ["electric screwdriver"]}),
    ("loose_step", "cm7, the air blowing at the end - which way should the gun point?", {"all": ["downward"]}),
    # part_ref
    ("part_ref", "what is p17 for", {"all": ["screw"]}),
    ("part_ref", "What is part p212?", {"all": ["lock nut"]}),
    ("part_ref", "How many of part p72 go into cm14?", {"pattern": r"\b2\b|two"}),
    ("part_ref", "which connectors use part p44?", {"pattern": has("cm1", "cm2", "cm3")}),
    ("part_ref", "how many p12 are installed on cm13?", {"pattern": r"\b12\b|twelve"}),
    # refuse
    ("refuse", "How long does the laser marking take on cm4?", {"refuse": True}),
    ("refuse", "What's the total cycle time for connector cm1?", {"refuse": True}),
    ("refuse", "What torque value is specified for the bonnet on prv1?", {"refuse": True}),
    ("refuse", "How many steps are in connector cm20?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for the valve?", {"refuse": True}),
    ("refuse", "How many seconds is the high-pressure air blow on cm15?", {"refuse": True}),
    ("refuse", "What does one prv1 cost to build?", {"refuse": True}),
    ("refuse", "What air pressure should the blow-off gun run at?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for cat, q, e in Q:
        f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
