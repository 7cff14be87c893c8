"""Write questions.jsonl of the blind274 held-out set (run from this folder)."""

import json
from pathlib import Path

B = r"\bBGP4\b"
F = r"\bFSW6\b"
D = r"\bDBP2\b"


def both(*pats):
    return "".join(f"(?=[\\s\\S]*{p})" for p in pats)


Q = [
    # first_last 6
    ("first_last", "Which operation opens the assembly routing of the BGP4 bilge pump?", {"all": ["Seat motor"]}),
    ("first_last", "For the audit file, please state the final operation performed on BGP4.", {"all": ["Leak test"]}),
    ("first_last", "What is the first thing the operator does when building the float switch FSW6?", {"all": ["Mount switch housing"]}),
    ("first_last", "Kindly confirm which step concludes the FSW6 assembly.", {"all": ["Switch test"]}),
    ("first_last", "With which operation does assembly of the diaphragm pump DBP2 begin?", {"all": ["Mount pump body"]}),
    ("first_last", "What is the last operation in the DBP2 instruction?", {"all": ["Flow test"]}),
    # product_tools 5
    ("product_tools", "Please list all tools required to assemble BGP4.",
     {"all": ["motor press", "seal press", "impeller driver", "crimp tool", "torque driver", "leak tester"]}),
    ("product_tools", "Which equipment must be available at the station for the FSW6 float switch?",
     {"all": ["holding nest", "ESD tweezers", "crimp tool", "hinge pin press", "dispensing gun", "continuity tester"]}),
    ("product_tools", "Kindly enumerate the tooling used across the whole DBP2 build.",
     {"all": ["assembly fixture", "seal press", "valve inserter", "torque driver", "crimp tool", "open-end wrench", "leak tester"]}),
    ("product_tools", "Is a torque driver among the tools used on the FSW6?", {"yes": False}),
    ("product_tools", "Does the BGP4 routing call for a leak tester?", {"yes": True}),
    # product_parts 4
    ("product_parts", "Please list every part that goes into the BGP4 pump.",
     {"ids": ["p8980", "p8981", "p8982", "p8983", "p8984", "p8985", "p8986"]}),
    ("product_parts", "Which components make up the reed float switch FSW6?",
     {"ids": ["p8990", "p8991", "p8992", "p8993", "p8994", "p8995", "p8996"]}),
    ("product_parts", "For the bill of materials check, name all parts consumed by DBP2.",
     {"ids": ["p8997", "p8998", "p8999", "p8987", "p8985", "p8984", "p8988"]}),
    ("product_parts", "What is the base part of the DBP2 diaphragm pump?", {"ids": ["p8997"]}),
    # before_after 7
    ("before_after", "On BGP4, which operation has to be completed directly before the impeller is mounted?",
     {"all": ["Fit shaft seal"], "none": ["Crimp power leads", "Leak test"]}),
    ("before_after", "What must be finished before the strainer base can be closed on BGP4?",
     {"all": ["Mount impeller", "Crimp power leads"], "none": ["Leak test"]}),
    ("before_after", "Which operations on BGP4 directly follow seating the motor?",
     {"all": ["Fit shaft seal", "Crimp power leads"], "none": ["Leak test", "Close strainer base"]}),
    ("before_after", "In DBP2, which steps need to be done before the pump cover is screwed on?",
     {"all": ["Fit diaphragm", "Insert check valves"], "none": ["Flow test", "Fit hose barbs", "Crimp motor leads"]}),
    ("before_after", "What comes immediately after screwing the pump cover on the DBP2?",
     {"all": ["Crimp motor leads", "Fit hose barbs"], "none": ["Mount pump body", "Fit diaphragm"]}),
    ("before_after", "Kindly list all operations on DBP2 that must be completed, directly or indirectly, before the flow test.",
     {"all": ["Mount pump body", "Fit diaphragm", "Insert check valves", "Screw pump cover", "Crimp motor leads", "Fit hose barbs"]}),
    ("before_after", "Is the leak test on BGP4 carried out after the shaft seal has been fitted?", {"yes": True}),
    # times 7
    ("times", "How long does step 4 of BGP4 take?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "What is the total assembly time for BGP4?", {"pattern": r"\b390\b|6\.5 min"}),
    ("times", "Please state the time allowed for the leak test on BGP4.", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "How much time is planned for potting the FSW6 electronics?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What is the overall build time of the float switch FSW6?", {"pattern": r"\b310\b"}),
    ("times", "How many seconds are allotted to inserting the reed switch on FSW6?", {"pattern": r"\b35\b"}),
    ("times", "Kindly confirm the duration of the shaft seal fitting on BGP4.", {"pattern": r"\b40\b"}),
    # counts 6
    ("counts", "How many steps does the BGP4 routing contain?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "What is the number of operations in the DBP2 assembly instruction?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct parts are used on FSW6?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different tools does the DBP2 build require?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many stainless screws are fitted on DBP2 in total?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Please state the number of steps in the FSW6 process.", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using 6
    ("products_using", "Which products are assembled using the crimp tool?", {"pattern": both(B, F, D)}),
    ("products_using", "Please list the products whose routing calls for a torque driver.", {"pattern": both(B, D), "none": ["FSW6"]}),
    ("products_using", "In which products is the seal press used?", {"pattern": both(B, D), "none": ["FSW6"]}),
    ("products_using", "Which of our products go through a leak tester?", {"pattern": both(B, D), "none": ["FSW6"]}),
    ("products_using", "Which products contain part p8985?", {"pattern": both(B, D), "none": ["FSW6"]}),
    ("products_using", "Where is the continuity tester used?", {"pattern": F, "none": ["BGP4", "DBP2"]}),
    # loose_step 6
    ("loose_step", "On the BGP4, which tool handles the part of the job where the lip seal goes into the housing bore?", {"all": ["seal press"]}),
    ("loose_step", "What time is allowed on BGP4 for putting the connectors on the motor wires?", {"pattern": r"\b90\b|1\.5 min"}),
    ("loose_step", "For the FSW6, what tool is used when the housing gets filled with the compound?", {"all": ["dispensing gun"]}),
    ("loose_step", "Which parts go in when the float arm is snapped onto the hinge of the FSW6?", {"ids": ["p8994", "p8995"]}),
    ("loose_step", "On DBP2, what tool is used when the valves are pushed into the ports?", {"all": ["valve inserter"]}),
    ("loose_step", "What must be done on DBP2 before the barbs for the hoses get screwed in?",
     {"all": ["Screw pump cover"], "none": ["Flow test", "Crimp motor leads"]}),
    # part_ref 5
    ("part_ref", "What is part p8983?", {"all": ["impeller"]}),
    ("part_ref", "How many of part p8999 are installed on DBP2?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "In which step of FSW6 is p8991 installed?", {"all": ["Insert reed switch"]}),
    ("part_ref", "Kindly confirm the quantity of p8984 per BGP4.", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What tool is used to install p8996?", {"all": ["dispensing gun"]}),
    # refuse 8
    ("refuse", "What is the rated flow of the BGP4 pump in litres per hour?", {"refuse": True}),
    ("refuse", "Which supplier delivers the reed switches for FSW6?", {"refuse": True}),
    ("refuse", "What torque is specified for the pump cover screws on DBP2?", {"refuse": True}),
    ("refuse", "How long does the flow test on DBP2 take?", {"refuse": True}),
    ("refuse", "What test pressure is applied during the BGP4 leak test?", {"refuse": True}),
    ("refuse", "Who approved revision B of the BGP4 routing?", {"refuse": True}),
    ("refuse", "What is the cure time of the potting compound on FSW6?", {"refuse": True}),
    ("refuse", "What is the total assembly time of DBP2?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))
