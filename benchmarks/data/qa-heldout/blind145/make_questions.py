"""Writes questions.jsonl for blind145 (expectations checked against `kb show <ID> --json`)."""
import json
from pathlib import Path


def prods(*ps):
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in ps)


Q = [
    # first_last
    ("first_last", "what does cm4 start with?", {"all": ["Laser marking"]}),
    ("first_last", "On cm13, which operation closes out the sequence?", {"all": ["Withstand voltage test"]}),
    ("first_last", "first job on the cm16 connector?", {"all": ["Break off"]}),
    ("first_last", "Tell me the final step listed for cm14.", {"all": ["Withstand voltage test"]}),
    ("first_last", "Where does the cm19 process begin?", {"all": ["carrier tape"]}),
    ("first_last", "cm2 - what's operation number one?", {"all": ["Install contact"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the stations for prv1?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "list the tools for building cm13", {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "What equipment does the cm16 routing call for?",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "tools used on cm4?", {"all": ["withstand voltage continuity tester"]}),
    ("product_tools", "For cm17, what gauges and test gear are used?",
     {"all": ["go/no-go gauge", "test fixture", "DP series"]}),
    # product_parts
    ("product_parts", "Give me the full list of part numbers in the prv1 valve.",
     {"ids": [f"p{n}" for n in range(201, 213)]}),
    ("product_parts", "which parts are in cm13?", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "All part numbers that appear in the cm1 instructions, please.",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p17", "p65"]}),
    ("product_parts", "What components end up built into cm12, leaving out the check tooling?",
     {"ids": ["p26", "p50", "p42"]}),
    # before_after
    ("before_after", "On prv1, what has to be done right before op 50 can start?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Pre-tighten", "Apply torque"]}),
    ("before_after", "prv1: once the stem assembly is installed, what's the next operation?",
     {"all": ["Tighten lock nut"], "none": ["Pre-tighten", "Install seat O-ring"]}),
    ("before_after", "Everything that needs finishing, directly or indirectly, before the diaphragm can go into prv1?",
     {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring",
              "Press-fit guide bushing"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Apply torque"]}),
    ("before_after", "Which prv1 operations have no predecessor, so we can start them straight away?",
     {"all": ["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
      "none": ["Apply torque", "Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "After the spring assembly goes on in prv1, which steps follow immediately?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Install diaphragm"]}),
    ("before_after", "cm14: what's the step just before the guide pins are fitted?",
     {"all": ["fastener"], "none": ["Snap-fit"]}),
    ("before_after", "In the cm15 sequence, what comes after the CCD inspection?",
     {"all": ["TPA"]}),
    # times
    ("times", "How long does op 90 take on prv1?", {"pattern": r"\b138\b"}),
    ("times", "time for pressing the guide bushing into the body on prv1?", {"pattern": r"\b102\b"}),
    ("times", "What's the total assembly time for one prv1, all operations added up?",
     {"pattern": r"\b1,?135\b|18\s*min(utes?)?\s*(and\s*)?55|18\.9"}),
    ("times", "prv1: pre-tightening the bonnet plus the final torque step, how many seconds together?",
     {"pattern": r"\b145\b|2\s*min(utes?)?\s*(and\s*)?25"}),
    ("times", "If I add the seat O-ring step and the valve seat press-fit on prv1, what's the combined time?",
     {"pattern": r"\b206\b|3\s*min(utes?)?\s*(and\s*)?26"}),
    ("times", "Which single operation in prv1 takes the longest, and how long is it?",
     {"all": ["Install stem assembly"], "pattern": r"\b147\b"}),
    ("times", "prv1 op 40 duration?", {"pattern": r"\b94\b"}),
    # counts
    ("counts", "How many operations are there in the prv1 routing?", {"pattern": r"\b12\b|twelve"}),
    ("counts", "number of steps for cm16?", {"pattern": r"\b28\b"}),
    ("counts", "How many steps does the cm18 process have in total?", {"pattern": r"\b22\b"}),
    ("counts", "how many positioning springs go into a cm12?", {"pattern": r"\b14\b"}),
    ("counts", "How many different tools does prv1 need?", {"pattern": r"\b4\b|four"}),
    ("counts", "On cm15, how many positioning claws are fitted?", {"pattern": r"\b3\b|three"}),
    # products_using
    ("products_using", "Which connectors use the electric screwdriver?",
     {"pattern": prods("cm1", "cm13", "cm14"), "none": ["cm2", "cm4", "prv1"]}),
    ("products_using", "where is a hand press used - which products?",
     {"pattern": prods("cm9", "cm16", "cm18", "cm19"), "none": ["cm4", "prv1"]}),
    ("products_using", "What products share the automation equipment?",
     {"pattern": prods("cm2", "cm3"), "none": ["cm4", "prv1"]}),
    ("products_using", "Which products is part p44 used in?",
     {"pattern": prods("cm1", "cm2", "cm3"), "none": ["cm4", "cm5"]}),
    ("products_using", "The M2x16 pan head screws p84 - which connectors take them?",
     {"pattern": prods("cm13", "cm14"), "none": ["cm2", "cm4"]}),
    ("products_using", "which connectors need the foolproof base p67?",
     {"pattern": prods("cm7", "cm10", "cm11"), "none": ["cm2", "cm4", "cm5"]}),
    # loose_step
    ("loose_step", "On prv1, how long is the bit where the O-ring goes onto the stem?", {"pattern": r"\b102\b"}),
    ("loose_step", "prv1, the step where the bonnet gets torqued to spec: what tool is used?",
     {"all": ["thread tightening tool"]}),
    ("loose_step", "Which parts are involved when the stem is pushed into the core on prv1?",
     {"ids": ["p209", "p210"]}),
    ("loose_step", "cm14 - the step where the part gets dunked in oil: which part number is the oil?",
     {"ids": ["p83"]}),
    ("loose_step", "For cm19, what temperature is the heat shrink equipment preheated to?", {"pattern": r"\b290\b"}),
    ("loose_step", "On cm16, when the stripped wires get tinned, how hot is it?", {"pattern": r"420\D{0,12}450"}),
    # part_ref
    ("part_ref", "what is p17 for?", {"all": ["screw"]}),
    ("part_ref", "What's p85?", {"all": ["CCD"]}),
    ("part_ref", "how many of part p72 get installed?", {"all": ["guide pin"], "pattern": r"\b2\b|two"}),
    ("part_ref", "p26 - what is it and how many per unit?", {"all": ["positioning spring"], "pattern": r"\b14\b"}),
    ("part_ref", "what does p211 refer to?", {"all": ["guide bushing"]}),
    # refuse
    ("refuse", "How long does the laser marking take on cm4?", {"refuse": True}),
    ("refuse", "What's the total cycle time for cm16?", {"refuse": True}),
    ("refuse", "how many seconds is the snap-fit on cm6?", {"refuse": True}),
    ("refuse", "What torque value is the prv1 bonnet tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the valve body for prv1?", {"refuse": True}),
    ("refuse", "What material is the prv1 diaphragm made of?", {"refuse": True}),
    ("refuse", "what test voltage is used in the cm17 continuity withstand voltage test?", {"refuse": True}),
    ("refuse", "How many operators do we need on the cm18 line?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps({"category": c, "question": q, "expect": e}) + "\n" for c, q, e in Q))
print(len(Q))
