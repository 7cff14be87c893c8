"""Write questions.jsonl of the blind313 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern matching every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "Which operation starts the spray gun needle SGN8?", {"all": ["Clamp needle blank"]}),
    ("first_last", "What is the final operation on the HVLP air cap ACX3 before it leaves the line?", {"all": ["Flow test"]}),
    ("first_last", "On NSC6, what does the operator do first?", {"all": ["Place cartridge housing"]}),
    ("first_last", "Please state the last step of the needle seal cartridge instruction.", {"all": ["Leak test"]}),
    ("first_last", "RJA5 - opening operation?", {"all": ["Seat cap shell"]}),
    ("first_last", "With which operation is the SGN8 needle completed?", {"all": ["Check tip concentricity"]}),
    # product_tools
    ("product_tools", "List every tool required to build SGN8.",
     {"all": ["collet fixture", "tip grinder", "polishing spindle", "torque wrench", "spring pliers", "dial indicator"]}),
    ("product_tools", "Which tools and fixtures does the ACX3 routing call for?",
     {"all": ["cap nest", "micro drill", "deburring brush", "arbor press", "O-ring pick", "torque wrench", "airflow test bench"]}),
    ("product_tools", "What equipment is needed at the station for the needle seal cartridge NSC6?",
     {"all": ["seal fixture", "packing press", "spring pliers", "torque wrench", "pressure decay tester"]}),
    ("product_tools", "I need the complete tool list for the round-jet air cap.",
     {"all": ["cap nest", "arbor press", "O-ring pick", "torque wrench", "airflow test bench"]}),
    ("product_tools", "Is a dial indicator used anywhere in the ACX3 process?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for spray gun needle SGN8.",
     {"ids": ["p10560", "p10561", "p10562", "p10563", "p10564", "p10565"]}),
    ("product_parts", "Which part numbers go into the HVLP air cap?",
     {"ids": ["p10566", "p10567", "p10568", "p10569"]}),
    ("product_parts", "What components are consumed when assembling NSC6?",
     {"ids": ["p10570", "p10563", "p10571", "p10572", "p10573"]}),
    ("product_parts", "Bill of materials for RJA5, please.",
     {"ids": ["p10574", "p10575", "p10568", "p10576"]}),
    # before_after
    ("before_after", "On SGN8, which steps must be finished immediately before the adjustment knob is mounted?",
     {"all": ["Polish needle tip", "Insert needle spring"], "none": ["Check tip concentricity"]}),
    ("before_after", "What is the next operation after the packing nut is fitted on the SGN8 needle?",
     {"all": ["Insert needle spring"], "none": ["Grind needle tip", "Polish needle tip", "Check tip concentricity"]}),
    ("before_after", "Which operations all have to be completed, directly or indirectly, before the tip concentricity check on SGN8?",
     {"all": ["Clamp needle blank", "Grind needle tip", "Polish needle tip", "Fit packing nut", "Insert needle spring",
              "Mount adjustment knob"]}),
    ("before_after", "For ACX3: does the deburring of the horn holes have to be done before the O-ring is fitted?",
     {"yes": False}),
    ("before_after", "What are the direct predecessors of operation 60 in the ACX3 routing?",
     {"all": ["Deburr horn holes", "Fit O-ring"], "none": ["Flow test"]}),
    ("before_after", "Once the jet insert has been pressed into the RJA5 shell, what is done next?",
     {"all": ["Fit O-ring"], "none": ["Thread knurled ring", "Flow test"]}),
    ("before_after", "Which step precedes screwing in the gland nut on the needle seal cartridge?",
     {"all": ["Fit spacer washer"], "none": ["Leak test"]}),
    # times
    ("times", "How long does step 2 of SGN8 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What is the total assembly time of the spray gun needle SGN8?", {"pattern": r"\b395\b"}),
    ("times", "State the duration of the flow test on the HVLP air cap.", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "Sum of all operation times for ACX3?", {"pattern": r"\b275\b"}),
    ("times", "How much time is allowed for threading on the knurled ring of RJA5?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What does the complete RJA5 process add up to in time?", {"pattern": r"\b255\b"}),
    ("times", "How many seconds are planned for polishing the needle tip on SGN8?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps does the SGN8 routing have?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations in the needle seal cartridge instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used for ACX3?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts make up the round-jet air cap RJA5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many distinct tools does NSC6 require?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Count the operations listed for RJA5.", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the torque wrench?", {"pattern": both("sgn8", "acx3", "nsc6", "rja5")}),
    ("products_using", "Where are the spring pliers needed - which products?",
     {"pattern": both("sgn8", "nsc6"), "none": ["ACX3", "RJA5"]}),
    ("products_using", "Which assemblies contain part p10563?", {"pattern": both("sgn8", "nsc6"), "none": ["ACX3", "RJA5"]}),
    ("products_using", "In which products is p10568 installed?", {"pattern": both("acx3", "rja5"), "none": ["SGN8", "NSC6"]}),
    ("products_using", "Which products are checked on the airflow test bench?",
     {"pattern": both("acx3", "rja5"), "none": ["SGN8", "NSC6"]}),
    ("products_using", "Which products need the packing press?",
     {"pattern": both("nsc6"), "none": ["SGN8", "ACX3", "RJA5"]}),
    # loose_step
    ("loose_step", "On NSC6, what tool is used for the bit where the lip seal gets pushed into the housing?",
     {"all": ["packing press"]}),
    ("loose_step", "Which machine does the tip grinding on SGN8?", {"all": ["tip grinder"]}),
    ("loose_step", "When the holes are drilled into the horns of ACX3, how long is that supposed to take?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("loose_step", "For RJA5, which tool tightens the knurled ring onto the shell?", {"all": ["torque wrench"]}),
    ("loose_step", "Which part number is used in the SGN8 step where the spring goes over the shank?", {"ids": ["p10564"]}),
    ("loose_step", "What instrument checks NSC6 for leaks at the end?", {"all": ["pressure decay tester"]}),
    # part_ref
    ("part_ref", "What is part p10575?", {"all": ["jet insert"]}),
    ("part_ref", "How many of p10563 go into one NSC6 cartridge?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Quantity of p10563 required per SGN8 needle?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which product is part p10570 used in?", {"pattern": r"\bnsc6\b"}),
    ("part_ref", "Is p10561 the base part of SGN8?", {"yes": False}),
    # refuse
    ("refuse", "To what torque is the gland nut on the needle seal cartridge tightened?", {"refuse": True}),
    ("refuse", "Who is the supplier of the O-rings used on the air caps?", {"refuse": True}),
    ("refuse", "What air pressure is applied during the ACX3 flow test?", {"refuse": True}),
    ("refuse", "How many seconds does the leak test on NSC6 take?", {"refuse": True}),
    ("refuse", "What grit of grinding wheel is fitted to the tip grinder for SGN8?", {"refuse": True}),
    ("refuse", "How many operators are assigned to the RJA5 line?", {"refuse": True}),
    ("refuse", "What does the adjustment knob of the SGN8 needle cost per piece?", {"refuse": True}),
    ("refuse", "What is the first operation for the spray gun needle SGN9?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
