"""Write questions.jsonl of the blind468 held-out set (run from this folder).

    /path/to/.venv/bin/python make_questions.py

Each question is written by hand in the voice of a shift lead talking to a voice assistant; the
expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """Every product ID named, as whole words, in any order and across lines."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


FJC3_TOOLS = ["cap nest", "arbor press", "O-ring pick", "torque wrench", "airflow test bench"]
LVA6_TOOLS = ["cap nest", "arbor press", "screen tweezers", "O-ring pick", "torque screwdriver", "laser marker",
              "airflow test bench"]
FNC2_TOOLS = ["needle fixture", "seal press", "spring tweezers", "needle guide sleeve", "packing nut wrench",
              "knob spanner", "leak tester"]
CFN9_TOOLS = ["needle fixture", "arbor press", "UV curing lamp", "spring tweezers", "torque wrench", "needle gauge"]

Q = [
    # first_last
    ("first_last", "okay so whats the very first thing you do on the fjc3",
     {"all": ["Seat cap body"]}),
    ("first_last", "um on lva6 what do we end with whats the last operation",
     {"all": ["Flow test"], "none": ["Laser mark rim"]}),
    ("first_last", "the fluid needle cartridge where does that one start",
     {"all": ["Clamp cartridge housing"]}),
    ("first_last", "fnc2 last step please",
     {"all": ["Leak test"]}),
    ("first_last", "so for cfn9 what do they kick off with",
     {"all": ["Seat needle shank"]}),
    ("first_last", "and what is the final thing done on the carbide tip needle",
     {"all": ["Check tip runout"]}),

    # product_tools
    ("product_tools", "what tools do i need to lay out for building the fjc3",
     {"all": FJC3_TOOLS}),
    ("product_tools", "okay um give me all the tools on the lva6 routing",
     {"all": LVA6_TOOLS, "none": ["torque wrench"]}),
    ("product_tools", "which tooling does the fluid needle cartridge take start to finish",
     {"all": FNC2_TOOLS}),
    ("product_tools", "cfn9 uh list of tools",
     {"all": CFN9_TOOLS, "none": ["cap nest"]}),
    ("product_tools", "so for the lvlp cap what do the operators need tool wise",
     {"all": LVA6_TOOLS}),

    # product_parts
    ("product_parts", "what parts go into an fjc3",
     {"ids": ["p13140", "p13141", "p13142", "p13143", "p13144"]}),
    ("product_parts", "okay so the lva6 what parts do i have to kit for it",
     {"ids": ["p13145", "p13146", "p13147", "p13143", "p13148"]}),
    ("product_parts", "um the bill of parts for fnc2 all of them",
     {"ids": ["p13149", "p13150", "p13151", "p13152", "p13153", "p13154"]}),
    ("product_parts", "which parts does the carbide tip fluid needle use",
     {"ids": ["p13155", "p13156", "p13157", "p13151", "p13158"]}),

    # before_after
    ("before_after", "okay before they thread the retaining ring on the fjc3 what has to be done already",
     {"all": ["Press horn inserts", "Press centre jet"], "none": ["Fit O-ring", "Flow test"]}),
    ("before_after", "um what comes right after the o ring goes on for fjc3",
     {"all": ["Flow test"], "none": ["Thread retaining ring", "Press horn inserts", "Press centre jet"]}),
    ("before_after", "what needs to be finished before op fifty on the lva6",
     {"all": ["Insert mesh screen", "Fit O-ring"], "none": ["Laser mark rim", "Flow test"]}),
    ("before_after", "before the laser marking on lva6 which steps all have to be done not just the one right before",
     {"all": ["Load cap body", "Press distribution ring", "Insert mesh screen", "Fit O-ring",
              "Drive locking screws"], "none": ["Flow test"]}),
    ("before_after", "so on fnc2 what do i have to do before sliding the fluid needle in",
     {"all": ["Insert packing seal", "Insert needle spring"],
      "none": ["Screw packing nut", "Fit adjustment knob", "Leak test"]}),
    ("before_after", "once the needle is slid in on the fnc2 what can they do next",
     {"all": ["Screw packing nut", "Fit adjustment knob"],
      "none": ["Insert packing seal", "Insert needle spring", "Clamp cartridge housing"]}),
    ("before_after", "on the cfn9 what step comes after the tip joint gets bonded",
     {"all": ["Fit needle spring"], "none": ["Press carbide tip", "Check tip runout"]}),

    # times
    ("times", "how long is step two on the fjc3",
     {"pattern": r"\b45\b"}),
    ("times", "whats the total time for one fjc3 all steps together",
     {"pattern": r"\b295\b"}),
    ("times", "um how much time do they get for driving the locking screws on lva6",
     {"pattern": r"\b90\b|\b1\.5\s*min"}),
    ("times", "okay total cycle for the lva6 added up",
     {"pattern": r"\b360\b|\b6\s*min"}),
    ("times", "on cfn9 the bonding where the joint gets cured how many seconds is that",
     {"pattern": r"\b90\b"}),
    ("times", "how long does a whole cfn9 needle take",
     {"pattern": r"\b260\b"}),
    ("times", "lva6 op seventy how long",
     {"pattern": r"\b120\b|\b2\s*min"}),

    # counts
    ("counts", "how many steps are on the lva6",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many operations does the cfn9 have",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "um how many different parts go into the fnc2",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools does the fjc3 use",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "okay so how many tools for the cfn9 altogether",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many locking screws go in one lva6",
     {"pattern": r"\b3\b|\bthree\b"}),

    # products_using
    ("products_using", "which products use the arbor press",
     {"pattern": prods("FJC3", "LVA6", "CFN9"), "none": ["FNC2"]}),
    ("products_using", "um where do we use p13143 which products",
     {"pattern": prods("FJC3", "LVA6"), "none": ["FNC2", "CFN9"]}),
    ("products_using", "what products need the needle spring",
     {"pattern": prods("FNC2", "CFN9"), "none": ["FJC3", "LVA6"]}),
    ("products_using", "okay the torque wrench which of our products is that on",
     {"pattern": prods("FJC3", "CFN9"), "none": ["LVA6", "FNC2"]}),
    ("products_using", "which products get loaded in the needle fixture",
     {"pattern": prods("FNC2", "CFN9"), "none": ["FJC3", "LVA6"]}),
    ("products_using", "so the airflow test bench what products run on it",
     {"pattern": prods("FJC3", "LVA6"), "none": ["FNC2", "CFN9"]}),

    # loose_step
    ("loose_step", "the bit on fjc3 where the little middle bushing gets pressed in which step is that",
     {"pattern": r"Press centre jet|\bstep 3\b"}),
    ("loose_step", "on lva6 when they drop the screen in what tool do they use for that",
     {"all": ["screen tweezers"]}),
    ("loose_step", "for fnc2 the part where the knob goes on the back what part number is the knob",
     {"ids": ["p13154"]}),
    ("loose_step", "the glue and uv step on cfn9 what number step is that",
     {"pattern": r"\b3\b|\bthird\b"}),
    ("loose_step", "um the one where they check the fan pattern on fjc3 how long is it",
     {"pattern": r"\b120\b|\b2\s*min"}),
    ("loose_step", "the pressure check at the end of the fnc2 what do they use for it",
     {"all": ["leak tester"]}),

    # part_ref
    ("part_ref", "what is p13146 for",
     {"pattern": r"distribution ring"}),
    ("part_ref", "how many of part p13148 go in",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "okay whats p13157",
     {"all": ["retaining compound"]}),
    ("part_ref", "um p13150 which step uses that one",
     {"all": ["Insert packing seal"]}),
    ("part_ref", "how many p13141 do we put in one cap",
     {"pattern": r"\b2\b|\btwo\b"}),

    # refuse
    ("refuse", "how long does the leak test take on fnc2",
     {"refuse": True}),
    ("refuse", "what torque do they set on the wrench for the fjc3 retaining ring",
     {"refuse": True}),
    ("refuse", "um what air pressure do we run the flow test at on the lva6",
     {"refuse": True}),
    ("refuse", "who supplies the carbide tips for the cfn9",
     {"refuse": True}),
    ("refuse", "how many cfn9 needles did we build last shift",
     {"refuse": True}),
    ("refuse", "okay so whats the first step on the zpx7 trigger",
     {"refuse": True}),
    ("refuse", "what does the viton o ring cost each",
     {"refuse": True}),
    ("refuse", "what wavelength is the uv curing lamp on the cfn9 line",
     {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
