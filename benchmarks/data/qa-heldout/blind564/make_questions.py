"""Write questions.jsonl of the blind564 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ["TBS58", "ABW73", "WSB46", "FSB83"]


def using(*ids):
    """Whole-word match of every product in ids; the other products must not be named."""
    pat = "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)
    exp = {"pattern": pat}
    others = [p for p in PRODUCTS if p not in ids]
    if others:
        exp["none"] = others
    return exp


def secs(n, minutes=None):
    pat = rf"\b{n}\b"
    if minutes:
        pat += "|" + rf"\b{re.escape(minutes)}\s*min"
    return {"pattern": pat}


def count(n, word):
    return {"pattern": rf"\b{n}\b|\b{word}\b"}


def ids(*nums):
    return {"ids": [f"p{n}" for n in nums]}


Q = [
    # first_last
    ("first_last", "Which operation opens the assembly sequence for the tilt bilge pump switch TBS58?", {"all": ["Clamp switch housing"]}),
    ("first_last", "What is the final operation carried out on ABW73?", {"all": ["Leak test"]}),
    ("first_last", "State the first step of the WSB46 routing.", {"all": ["Clamp base casting"]}),
    ("first_last", "With which operation is the flanged strainer base FSB83 completed?", {"all": ["Visual inspection"]}),
    ("first_last", "What is the concluding operation for TBS58?", {"all": ["Switching test"]}),
    ("first_last", "Please confirm the operation that starts the ABW73 assembly instruction.", {"all": ["Load base plate"]}),
    # product_tools
    ("product_tools", "List every tool required to assemble TBS58.",
     {"all": ["housing fixture", "tweezers", "soldering iron", "gland wrench", "potting dispenser", "torque driver", "tilt test stand"]}),
    ("product_tools", "Which tools does the air-bell bilge pump switch ABW73 call for?",
     {"all": ["assembly fixture", "seating tool", "snap pliers", "crimping pliers", "torque driver", "gland wrench", "leak test tank"]}),
    ("product_tools", "What tooling is needed for the weighted strainer base WSB46?",
     {"all": ["bench vise", "arbor press", "seating tool", "torque driver", "spigot wrench", "thread gauge"]}),
    ("product_tools", "Please give the complete set of tools used on FSB83.",
     {"all": ["flange fixture", "arbor press", "seating tool", "torque driver", "leak test tank", "thread gauge"],
      "none": ["spigot wrench", "bench vise"]}),
    ("product_tools", "Does the assembly of TBS58 involve a soldering iron?", {"yes": True}),
    # product_parts
    ("product_parts", "Which parts go into TBS58?", ids(14740, 14741, 14743, 14744, 14745, 14746, 14747, 14748)),
    ("product_parts", "Give me the full parts list for ABW73, with part numbers.", ids(14740, 14745, 14746, 14749, 14750, 14751, 14752)),
    ("product_parts", "What components make up the weighted strainer base WSB46?", ids(14740, 14753, 14754, 14755, 14756, 14757)),
    ("product_parts", "Enumerate the part numbers consumed in the FSB83 work instruction.", ids(14740, 14742, 14754, 14755, 14758, 14759)),
    # before_after
    ("before_after", "Which operation immediately follows Insert tilt element on TBS58?",
     {"all": ["Solder lead wires"], "none": ["Fit cable gland"]}),
    ("before_after", "What has to be completed before Pot electronics can begin on TBS58?",
     {"all": ["Solder lead wires", "Fit cable gland"], "none": ["Close cover", "Switching test"]}),
    ("before_after", "On ABW73, which steps must be done before the air bell is attached?",
     {"all": ["Fit diaphragm", "Connect leads"], "none": ["Fit cable gland", "Leak test"]}),
    ("before_after", "Which step comes directly after Mount microswitch in ABW73?",
     {"all": ["Connect leads"], "none": ["Fit diaphragm", "Leak test"]}),
    ("before_after", "On FSB83, must Clamp flanged base be complete before the mounting bracket is bolted on?", {"yes": True}),
    ("before_after", "Which operations of FSB83 depend directly on Clamp flanged base?",
     {"all": ["Press inlet bushing", "Fit flange gasket"], "none": ["Fit strainer screen", "Leak test", "Visual inspection"]}),
    ("before_after", "List all operations that precede Fasten screen ring in WSB46, directly or indirectly.",
     {"all": ["Clamp base casting", "Press inlet bushing", "Fit strainer screen"], "none": ["Attach hose spigot", "Final inspection"]}),
    # times
    ("times", "How long does step 3 of TBS58 take?", secs(90, "1.5")),
    ("times", "What time allowance is given for potting the electronics on TBS58?", secs(120, "2")),
    ("times", "What is the total assembly time of TBS58?", secs(440)),
    ("times", "What is the cycle time of op 50 on FSB83?", secs(65)),
    ("times", "What is the cumulative work content of the flanged strainer base FSB83?", secs(315)),
    ("times", "Is fastening the screen ring on WSB46 allotted 1.5 minutes?", {"yes": True}),
    ("times", "Sum of all step times for WSB46?", secs(290)),
    # counts
    ("counts", "How many steps does the TBS58 routing have?", count(7, "seven")),
    ("counts", "How many operations are listed for WSB46?", count(6, "six")),
    ("counts", "How many distinct tools are used on FSB83?", count(6, "six")),
    ("counts", "How many different part numbers appear in the ABW73 instruction?", count(7, "seven")),
    ("counts", "Is it correct that FSB83 has eight operations?", {"yes": False}),
    ("counts", "What is the number of tools listed for TBS58?", count(7, "seven")),
    # products_using
    ("products_using", "Which products use the torque driver?", using("TBS58", "ABW73", "WSB46", "FSB83")),
    ("products_using", "Which products require the gland wrench?", using("TBS58", "ABW73")),
    ("products_using", "For which of the products is the arbor press needed?", using("WSB46", "FSB83")),
    ("products_using", "Which products contain the inlet bushing p14754?", using("WSB46", "FSB83")),
    ("products_using", "Name the products whose assembly uses the seating tool.", using("ABW73", "WSB46", "FSB83")),
    ("products_using", "Where is the leak test tank employed?", using("ABW73", "FSB83")),
    # loose_step
    ("loose_step", "In TBS58, which operation is the one where the epoxy gets poured into the sensor pocket?", {"all": ["Pot electronics"]}),
    ("loose_step", "Which ABW73 step has the wires crimped onto the switch terminals?", {"all": ["Connect leads"]}),
    ("loose_step", "On WSB46, what is the step where the spigot gets screwed in?", {"all": ["Attach hose spigot"]}),
    ("loose_step", "Which FSB83 operation puts the gasket into the groove on the flange face?", {"all": ["Fit flange gasket"]}),
    ("loose_step", "Name the TBS58 operation where the steel ball sensor is dropped into its pocket.", {"all": ["Insert tilt element"]}),
    ("loose_step", "In ABW73, which step is the one where the rubber membrane is laid over the pressure chamber?", {"all": ["Fit diaphragm"]}),
    # part_ref
    ("part_ref", "What is part p14747?", {"pattern": r"potting compound"}),
    ("part_ref", "How many of part p14740 are needed for WSB46?", count(6, "six")),
    ("part_ref", "In which step of ABW73 is p14752 fitted?", {"all": ["Attach air bell"]}),
    ("part_ref", "What does part number p14758 refer to?", {"pattern": r"flanged base"}),
    ("part_ref", "How many p14740 screws does the mounting bracket on FSB83 take?", count(4, "four")),
    # refuse
    ("refuse", "How long does the leak test on ABW73 take?", {"refuse": True}),
    ("refuse", "What is the total assembly time of the air-bell bilge pump switch ABW73?", {"refuse": True}),
    ("refuse", "To what torque are the cover screws on TBS58 tightened?", {"refuse": True}),
    ("refuse", "At what trip angle does the TBS58 switching test take place?", {"refuse": True}),
    ("refuse", "Who supplies the strainer screen?", {"refuse": True}),
    ("refuse", "What is the unit price of the flanged base?", {"refuse": True}),
    ("refuse", "What test pressure is specified for the FSB83 leak test?", {"refuse": True}),
    ("refuse", "At what temperature is the potting compound in TBS58 cured?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
