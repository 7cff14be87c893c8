"""Write questions.jsonl of the blind122 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def ws(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "Hi, we have a new starter on the coin validator line this week. What's the very first job "
     "when building a CVA4?", {"all": ["Mount sensor board"]}),
    ("first_last", "Good morning, we're setting up the end-of-line station for the card reader bezel. Which "
     "operation closes out the CRB7 routing?", {"all": ["Card insertion test"]}),
    ("first_last", "Hello, quick one about the spiral dispensers. Where does assembly of a DSS3 begin?",
     {"all": ["Mount gear motor"]}),
    ("first_last", "And the last thing that's done on the DSS3 before it leaves the bench?",
     {"all": ["Rotation test"]}),
    ("first_last", "Hi team, I'm planning the first fixture position for the receipt printer module. Which step "
     "starts RPM6 off?", {"all": ["Clamp printer chassis"]}),
    ("first_last", "rpm6 final op?", {"all": ["Print test ticket"]}),
    # product_tools
    ("product_tools", "Hi, I'm putting together the tool board for the coin validator cell. Could you list every "
     "tool the CVA4 build needs?",
     {"all": ["ESD tweezers", "rail gauge", "spring hook", "torque driver", "programming adapter", "coin test rig"]}),
    ("product_tools", "Good afternoon, purchasing wants to know what tooling the card reader bezel line uses. "
     "What tools appear anywhere in the CRB7 routing?",
     {"all": ["bezel nest", "light pipe press", "snap fixture", "spring hook", "antenna roller", "torque driver",
              "label printer", "test card"]}),
    ("product_tools", "tools for dss3?",
     {"all": ["nut driver", "hex key", "ESD tweezers", "snap fixture", "motor test box"]}),
    ("product_tools", "Hello, we're moving the receipt printer module to another bench next month. Which tools "
     "do I need to bring over for RPM6?",
     {"all": ["assembly fixture", "ESD tweezers", "roller gauge", "torque driver", "snap fixture",
              "service laptop"]}),
    ("product_tools", "Hi again, the torque driver for the printer bench is already booked. Apart from that one, "
     "what other tools does the RPM6 assembly use?",
     {"all": ["assembly fixture", "ESD tweezers", "roller gauge", "snap fixture", "service laptop"]}),
    # product_parts
    ("product_parts", "Hi, stores is kitting the coin validator. Can you give me all the part numbers that go "
     "into one CVA4?", {"ids": ["p1650", "p1651", "p1652", "p1653", "p1654", "p1655", "p1656", "p1657"]}),
    ("product_parts", "Morning, I need the full bill of materials of the card reader bezel CRB7, part numbers "
     "please.", {"ids": ["p1657", "p1660", "p1661", "p1662", "p1663", "p1664", "p1665", "p1666", "p1667"]}),
    ("product_parts", "Which parts does the spiral dispenser DSS3 consist of?",
     {"ids": ["p1670", "p1671", "p1672", "p1673", "p1674", "p1675", "p1676", "p1677", "p1678"]}),
    ("product_parts", "Hello, we're pricing the receipt printer module for a kiosk customer. What parts are in "
     "RPM6?", {"ids": ["p1657", "p1680", "p1681", "p1682", "p1683", "p1684", "p1685", "p1686", "p1687"]}),
    # before_after
    ("before_after", "Hi, the operator on the CVA4 line wants to put the front cover on early. What has to be "
     "finished before the cover can be closed?",
     {"all": ["Install reject gate", "Connect gate solenoid"], "none": ["Load coin table", "Coin acceptance test"]}),
    ("before_after", "On the coin validator, once the coin rail is in, what's the next step?",
     {"all": ["Install reject gate"], "none": ["Connect gate solenoid", "Load coin table"]}),
    ("before_after", "Hello, on the bezel line we'd like to balance the work. Does bonding the antenna foil on "
     "CRB7 have to wait until the card throat is fitted?", {"yes": False}),
    ("before_after", "What has to happen right before the back plate gets fastened on the CRB7?",
     {"all": ["Mount shutter", "Bond antenna foil"], "none": ["Apply serial label", "Card insertion test"]}),
    ("before_after", "Hi, on DSS3, which operations are already done by the time the spiral coil gets mounted?",
     {"all": ["Mount gear motor", "Fit drive coupling", "Attach home switch"],
      "none": ["Clip price tag holder", "Rotation test"]}),
    ("before_after", "Good morning, on the receipt printer module, the auto-cutter has just been mounted. What "
     "can follow it directly?",
     {"all": ["Fit paper guide", "Connect control board"], "none": ["Install platen roller", "Fit print head"]}),
    ("before_after", "On RPM6, is the control board connected before the test ticket is printed?", {"yes": True}),
    # times
    ("times", "Hi, I'm checking the line balance on the coin validator. How long is the reject gate "
     "installation on CVA4 planned at?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What's the total assembly time of one CVA4, all steps added up?",
     {"pattern": r"\b420\b|\b7 ?min"}),
    ("times", "Hello, a quick one on the card reader bezel: how long does op 40 take?", {"pattern": r"\b45\b"}),
    ("times", "Good afternoon, for the quote I need the complete work content of a CRB7. What does it add up "
     "to?", {"pattern": r"\b270\b|4[.,]5 ?min"}),
    ("times", "The spin check at the very end of the dispenser spiral build, how much time is allowed for it?",
     {"pattern": r"\b90\b|1[.,]5 ?min"}),
    ("times", "Hi, how long does it take altogether to build one DSS3?",
     {"pattern": r"\b280\b|4 ?min(ute)?s?,? (and )?40"}),
    ("times", "Hello, on the coin validator the software gets loaded near the end. How much time is booked "
     "for that step?", {"pattern": r"\b120\b|\b2 ?min"}),
    # counts
    ("counts", "Hi, how many steps are in the CVA4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Good morning, for the work instruction layout: how many operations does the card reader bezel "
     "CRB7 go through?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers make up a DSS3?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Hello, how many distinct tools does the receipt printer module need across its steps?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "and how many tools on the spiral, dss3?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Hi, purchasing asks how many different part numbers the coin validator CVA4 has.",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Hi, the torque drivers are due for calibration next week. Which of our products use a "
     "torque driver?", {"pattern": ws("CVA4", "CRB7", "RPM6"), "none": ["DSS3"]}),
    ("products_using", "Good morning, we're short of ESD tweezers. Which products need them?",
     {"pattern": ws("CVA4", "DSS3", "RPM6"), "none": ["CRB7"]}),
    ("products_using", "Hello, the snap fixture has a cracked nest. Which product lines will that hit?",
     {"pattern": ws("CRB7", "DSS3", "RPM6"), "none": ["CVA4"]}),
    ("products_using", "Which products is the spring hook used on?",
     {"pattern": ws("CVA4", "CRB7"), "none": ["DSS3", "RPM6"]}),
    ("products_using", "Hi, our supplier changed the M2.5 screws. Which products take those screws?",
     {"pattern": ws("CVA4", "CRB7", "RPM6"), "none": ["DSS3"]}),
    ("products_using", "Hello, the label printer is going out for repair. Which products need it?",
     {"pattern": ws("CRB7"), "none": ["CVA4", "DSS3", "RPM6"]}),
    # loose_step
    ("loose_step", "Hi, on the coin validator, what tool do we use for the part where the coin table gets "
     "flashed into it?", {"all": ["programming adapter"]}),
    ("loose_step", "Hello, on the CRB7 there's the anti-skimming bit behind the card slot. What parts go in at "
     "that step?", {"ids": ["p1663", "p1664"]}),
    ("loose_step", "On DSS3, the step where the motor gets bolted to the bracket: which tool does it need?",
     {"all": ["nut driver"]}),
    ("loose_step", "Hi, on the receipt printer, what's the step called where the flex cable is pushed into its "
     "socket?", {"all": ["Fit print head"]}),
    ("loose_step", "Good morning, on the bezel, where the NFC foil is rolled onto the back, which tool does "
     "the operator use?", {"all": ["antenna roller"]}),
    ("loose_step", "The bit on the spiral where the price tag clip goes on the front, how long is that?",
     {"pattern": r"\b15\b"}),
    # part_ref
    ("part_ref", "Hi, I found a bin labelled p1655 at the coin validator bench. What is that part for?",
     {"all": ["gate solenoid"]}),
    ("part_ref", "How many of p1664 go into one CRB7?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Hello, how many p1657 screws does a card reader bezel take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "p1676, which product and which step?", {"all": ["DSS3", "Mount spiral coil"]}),
    ("part_ref", "Hi, on the receipt printer module, at which step is p1687 used?", {"all": ["Print test ticket"]}),
    # refuse
    ("refuse", "Hi, I'm balancing the printer bench. How long does mounting the auto-cutter on RPM6 take?",
     {"refuse": True}),
    ("refuse", "What's the total build time of one receipt printer module RPM6?", {"refuse": True}),
    ("refuse", "Hello, what torque should the front cover screws on the CVA4 be tightened to?", {"refuse": True}),
    ("refuse", "Good morning, who supplies the gear motor for the DSS3 spiral?", {"refuse": True}),
    ("refuse", "What does the coin test rig cost?", {"refuse": True}),
    ("refuse", "Hi, how many card reader bezels does the line turn out per shift?", {"refuse": True}),
    ("refuse", "Hello, what's the first step on the bill acceptor BNA2?", {"refuse": True}),
    ("refuse", "What paper width does the RPM6 print on?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
