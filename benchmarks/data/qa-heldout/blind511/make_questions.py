"""Write questions.jsonl of the blind511 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
Products: VPH3 (Markdown), DMM5 (CSV), TMM2 (Word, no times, document order), CPH6 (numbered text).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def only(*want, absent=()):
    """A whole-word pattern: every product in `want` named, none in `absent`."""
    parts = ["(?s)^"] + [f"(?=.*\\b{w.lower()}\\b)" for w in want] + [f"(?!.*\\b{a.lower()}\\b)" for a in absent]
    return "".join(parts)


Q = [
    # first_last
    ("first_last", "Which operation opens the assembly of the variable-pitch hub VPH3?", {"all": ["Mount hub body"]}),
    ("first_last", "With which operation does the VPH3 routing end?", {"all": ["Balance check"]}),
    ("first_last", "What is the final operation carried out on the damped motor mount DMM5?", {"all": ["Vibration test"]}),
    ("first_last", "Please state the first step of the TMM2 tilt motor mount instruction.", {"all": ["Clamp tilt bracket"]}),
    ("first_last", "Is it correct that the TMM2 instruction finishes with connecting the servo horn?", {"yes": False}),
    ("first_last", "Where does assembly of the coaxial hub CPH6 begin - which operation comes first?", {"all": ["Mount lower hub"]}),
    ("first_last", "Is it correct that the CPH6 process concludes with the dynamic balance?", {"yes": True}),
    # product_tools
    ("product_tools", "List every tool required to build VPH3.",
     {"all": ["hub arbor", "arbor press", "slider gauge", "grip pliers", "link pliers", "torque driver", "balancing stand"]}),
    ("product_tools", "For the audit record: which tools does the DMM5 routing sheet call for?",
     {"all": ["mount fixture", "grommet tool", "arbor press", "torque driver", "clip pliers", "vibration shaker"]}),
    ("product_tools", "What equipment is needed across the whole TMM2 work instruction?",
     {"all": ["bench vise", "bushing press", "torque driver", "pin punch", "hex key", "servo tester"]}),
    ("product_tools", "Enumerate the tools used on the coaxial propeller hub CPH6.",
     {"all": ["hub arbor", "arbor press", "torque driver", "balancing stand"], "none": ["slider gauge", "grip pliers", "link pliers"]}),
    ("product_tools", "Does the VPH3 routing require a bench vise at any step?", {"yes": False}),
    # product_parts
    ("product_parts", "Which part numbers go into VPH3?",
     {"ids": ["p13860", "p13861", "p13862", "p13863", "p13864", "p13865", "p13879"]}),
    ("product_parts", "Give me the complete parts list, by part ID, for the damped motor mount.",
     {"ids": ["p13866", "p13867", "p13868", "p13869", "p13870", "p13879"]}),
    ("product_parts", "What components does TMM2 consume, with their part numbers?",
     {"ids": ["p13871", "p13872", "p13873", "p13874", "p13875", "p13879"]}),
    ("product_parts", "Name all part IDs fitted on CPH6.", {"ids": ["p13877", "p13878", "p13861", "p13876", "p13879"]}),
    # before_after
    ("before_after", "Which operations feed directly into the attaching of the pitch links on VPH3?",
     {"all": ["Insert pitch slider", "Fit blade grips"], "none": ["Secure hub cap", "Balance check"]}),
    ("before_after", "On VPH3, does inserting the pitch slider depend on the pitch bearings having been pressed?", {"yes": False}),
    ("before_after", "What operation directly follows fitting the top plate on DMM5?",
     {"all": ["Screw plates"], "none": ["Place base plate", "Insert damper grommets"]}),
    ("before_after", "Which operations have to be finished, directly or indirectly, before the cable clip is attached on DMM5?",
     {"all": ["Place base plate", "Insert damper grommets", "Press motor adapter", "Fit top plate", "Screw plates"],
      "none": ["Vibration test"]}),
    ("before_after", "Is it correct that op 30 on DMM5 may start once the base plate is placed, without waiting for the grommets?",
     {"yes": True}),
    ("before_after", "What comes immediately after the tilt servo is mounted on TMM2?", {"all": ["Fit motor cradle"], "none": ["Sweep test"]}),
    ("before_after", "Before the upper hub can be stacked on CPH6, which steps must already be complete?",
     {"all": ["Mount lower hub", "Press drive shaft", "Fit pitch bearings"], "none": ["Tighten hub screws", "Dynamic balance"]}),
    # times
    ("times", "How long does step 2 of VPH3 take?", {"pattern": r"\b60\b|\b1\s*min|\bone minute"}),
    ("times", "What is the total assembly time of VPH3, all steps summed?", {"pattern": r"\b370\b|\b6\s*min\w*,?\s*(and\s*)?10\s*s"}),
    ("times", "Is it correct that fitting the blade grips on VPH3 is timed at 45 seconds?", {"yes": False}),
    ("times", "State the time allowed for op 70 on the DMM5 sheet.", {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "What does the damped motor mount add up to in total work content?", {"pattern": r"\b275\b|\b4\s*min\w*,?\s*(and\s*)?35\s*s"}),
    ("times", "How much time is given on CPH6 to the bit where the drive shaft goes into the lower hub?",
     {"pattern": r"\b60\b|\b1\s*min|\bone minute"}),
    ("times", "Overall duration of the CPH6 process, please.", {"pattern": r"\b480\b|\b8\s*min"}),
    # counts
    ("counts", "How many steps make up the VPH3 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations are listed in the TMM2 instruction?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does DMM5 require?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers appear in the CPH6 process?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many M3 screws does the damped motor mount take?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Is it correct that the CPH6 process uses four different tools?", {"yes": True}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": only("vph3", "dmm5", "tmm2", "cph6")}),
    ("products_using", "On which products is an arbor press used?", {"pattern": only("vph3", "dmm5", "cph6", absent=("tmm2",))}),
    ("products_using", "Which assemblies need the balancing stand?", {"pattern": only("vph3", "cph6", absent=("dmm5", "tmm2"))}),
    ("products_using", "Which products contain part p13861?", {"pattern": only("vph3", "cph6", absent=("dmm5", "tmm2"))}),
    ("products_using", "Where is p13879 fitted - list the products.", {"pattern": only("vph3", "dmm5", "tmm2", "cph6")}),
    ("products_using", "Is the mount fixture used by any product other than DMM5?", {"yes": False}),
    # loose_step
    ("loose_step", "In VPH3, which step is the one where the little links get hooked between slider and grips?",
     {"pattern": r"attach pitch links|\bstep 5\b"}),
    ("loose_step", "For DMM5, what tool is used when the rubber grommets get pushed into the corners?", {"all": ["grommet tool"]}),
    ("loose_step", "On TMM2, which tool is used for the part where the pin is driven through the cradle?", {"all": ["pin punch"]}),
    ("loose_step", "Which step number on CPH6 is the one where the four screws go through both hubs?", {"pattern": r"\b5\b"}),
    ("loose_step", "What tool does VPH3 use when the slider is pushed onto the hub shaft?", {"all": ["slider gauge"]}),
    ("loose_step", "What part is fitted on DMM5 when the clip gets snapped onto the arm side?", {"ids": ["p13870"]}),
    # part_ref
    ("part_ref", "What is part p13867 and where is it used?", {"all": ["damper grommet", "DMM5"]}),
    ("part_ref", "How many of p13863 does VPH3 need?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which step of CPH6 installs p13876?", {"all": ["Stack upper hub"]}),
    ("part_ref", "What is p13875?", {"all": ["pivot pin"]}),
    ("part_ref", "How many p13879 go into TMM2?", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "What torque value is specified for the torque driver when the VPH3 hub cap is secured?", {"refuse": True}),
    ("refuse", "Who approved revision B of the VPH3 routing?", {"refuse": True}),
    ("refuse", "How long does the sweep test on TMM2 take?", {"refuse": True}),
    ("refuse", "Which supplier provides the damper grommets for DMM5?", {"refuse": True}),
    ("refuse", "What residual imbalance, in g·mm, must the CPH6 hub meet after balancing?", {"refuse": True}),
    ("refuse", "How many propeller blades are mounted on CPH6?", {"refuse": True}),
    ("refuse", "Please list the operations for product ZRM4.", {"refuse": True}),
    ("refuse", "What output voltage does the servo tester deliver during the TMM2 sweep test?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
