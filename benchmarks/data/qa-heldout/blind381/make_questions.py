"""Write questions.jsonl of the blind381 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


TKV26_TOOLS = ["valve fixture", "disc tweezers", "spring hook", "O-ring tool", "torque wrench", "leak test bench"]
DCV73_TOOLS = ["valve fixture", "arbor press", "disc tweezers", "spring hook", "O-ring tool", "torque wrench",
               "nut driver", "flow test bench"]
PSD19_TOOLS = ["switch fixture", "hand press", "electric screwdriver", "spring hook", "calibration rig"]
PSK44_TOOLS = ["switch fixture", "O-ring tool", "spring compressor", "electric screwdriver", "calibration rig",
               "laser marker"]

Q = [
    # first / last
    ("first_last", "What's the very first thing done when building a TKV26?", {"all": ["Clamp valve body"]}),
    ("first_last", "Which operation closes out the DCV73 routing?", {"all": ["Back-flow test"]}),
    ("first_last", "On the diaphragm pressure switch, what is the last step?", {"all": ["Calibrate cut-out"]}),
    ("first_last", "How does assembly of the piston pressure switch PSK44 start?", {"all": ["Clamp housing"]}),
    ("first_last", "what's the final operation for psk44", {"all": ["Mark setting"]}),
    ("first_last", "Where do I begin on the discharge check valve DCV73?", {"all": ["Load body"]}),
    # tools of a whole product
    ("product_tools", "Which tools do I need for the whole TKV26 job?", {"all": TKV26_TOOLS}),
    ("product_tools", "List every tool used on DCV73.", {"all": DCV73_TOOLS}),
    ("product_tools", "What tooling does the PSD19 diaphragm switch call for?", {"all": PSD19_TOOLS}),
    ("product_tools", "I'm setting up a bench to build PSK44 - which tools should be there?", {"all": PSK44_TOOLS}),
    ("product_tools", "Is a torque wrench needed anywhere on PSD19?", {"yes": False}),
    # parts of a whole product
    ("product_parts", "Which parts go into TKV26?",
     {"ids": ["p11700", "p11701", "p11702", "p11703", "p11704", "p11705"]}),
    ("product_parts", "Give me the full parts list for the discharge check valve DCV73.",
     {"ids": ["p11706", "p11707", "p11708", "p11702", "p11703", "p11709", "p11710"]}),
    ("product_parts", "What part numbers make up a PSD19?",
     {"ids": ["p11711", "p11712", "p11713", "p11714", "p11715", "p11716", "p11717"]}),
    ("product_parts", "what parts does the piston pressure switch use",
     {"ids": ["p11718", "p11719", "p11703", "p11715", "p11713", "p11714"]}),
    # before / after, direct and transitive
    ("before_after", "What has to be done directly before the leak test on TKV26?",
     {"all": ["Screw end cap", "Fit unloader fitting"], "none": ["Insert valve disc", "Fit cap O-ring"]}),
    ("before_after", "Before the end cap gets screwed on in TKV26, which operations all have to be finished?",
     {"all": ["Clamp valve body", "Insert valve disc", "Fit return spring", "Fit cap O-ring"],
      "none": ["Fit unloader fitting", "Leak test"]}),
    ("before_after", "Once the valve body is clamped on TKV26, which operations can follow straight away?",
     {"all": ["Insert valve disc", "Fit cap O-ring", "Fit unloader fitting"],
      "none": ["Fit return spring", "Screw end cap", "Leak test"]}),
    ("before_after", "What comes right after Press seat ring on the DCV73?",
     {"all": ["Insert poppet"], "none": ["Fit poppet spring", "Fit guide O-ring"]}),
    ("before_after", "Which steps need to be complete before the spring guide is screwed into the DCV73 body?",
     {"all": ["Load body", "Press seat ring", "Insert poppet", "Fit poppet spring", "Fit guide O-ring"],
      "none": ["Fit compression nuts", "Back-flow test"]}),
    ("before_after", "On PSD19, list everything that has to be done before the cover can be closed.",
     {"all": ["Clamp switch base", "Seat diaphragm", "Mount microswitch", "Insert range spring"],
      "none": ["Calibrate cut-out"]}),
    ("before_after", "Once the diaphragm is seated on a PSD19, what's the next step that depends on it?",
     {"all": ["Insert range spring"], "none": ["Mount microswitch", "Close cover", "Calibrate cut-out"]}),
    ("before_after", "After the microswitch is mounted on PSK44, what do we do next?",
     {"all": ["Adjust differential"], "none": ["Mark setting", "Set range spring"]}),
    # times (seconds as stored; minutes where the document gives minutes)
    ("times", "How long does the leak test on TKV26 take?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "What's the total assembly time for one TKV26?", {"pattern": r"\b370\b"}),
    ("times", "How much time is allowed for step 5 of TKV26?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "How long does pressing in the seat ring take on DCV73?", {"pattern": r"\b35\b"}),
    ("times", "Add up all the DCV73 step times for me - what's the total?", {"pattern": r"\b280\b"}),
    ("times", "How long is the differential adjustment on the piston switch?", {"pattern": r"\b150\b|\b2\.5 ?min"}),
    ("times", "What's the total work content of PSK44, in seconds?", {"pattern": r"\b315\b"}),
    # counts
    ("counts", "How many steps are in the TKV26 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does DCV73 have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does PSD19 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many distinct part numbers go into PSK44?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different kinds of tool does the TKV26 tank check valve need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many steps does the piston pressure switch have?", {"pattern": r"\b6\b|\bsix\b"}),
    # products using a tool or part
    ("products_using", "Which products use the spring hook?",
     {"pattern": products("TKV26", "DCV73", "PSD19"), "none": ["PSK44"]}),
    ("products_using", "Where is the O-ring p11703 used?",
     {"pattern": products("TKV26", "DCV73", "PSK44"), "none": ["PSD19"]}),
    ("products_using", "Which of our assemblies need an electric screwdriver?",
     {"pattern": products("PSD19", "PSK44"), "none": ["TKV26", "DCV73"]}),
    ("products_using", "What products is the microswitch p11713 fitted to?",
     {"pattern": products("PSD19", "PSK44"), "none": ["TKV26", "DCV73"]}),
    ("products_using", "Which products call for the torque wrench?",
     {"pattern": products("TKV26", "DCV73"), "none": ["PSD19", "PSK44"]}),
    ("products_using", "Which products contain the return spring p11702?",
     {"pattern": products("TKV26", "DCV73"), "none": ["PSD19", "PSK44"]}),
    # a step found by loose words
    ("loose_step", "In TKV26, which step is the one where the nylon disc gets dropped onto the seat?",
     {"all": ["Insert valve disc"]}),
    ("loose_step", "What tool do I use when threading in the unloader tube fitting on TKV26?",
     {"all": ["torque wrench"]}),
    ("loose_step", "For DCV73, which operation is the one where you blow air in to check nothing leaks back?",
     {"all": ["Back-flow test"]}),
    ("loose_step", "On the discharge valve DCV73, what tool puts the nuts on the inlet and outlet ports?",
     {"all": ["nut driver"]}),
    ("loose_step", "On PSD19, which step is the one where the rubber membrane gets pressed in?",
     {"all": ["Seat diaphragm"]}),
    ("loose_step", "On PSK44, how long does squeezing the spring onto the piston stem take?", {"pattern": r"\b30\b"}),
    # a part asked about by its number
    ("part_ref", "What is p11705 used for?", {"all": ["unloader"]}),
    ("part_ref", "How many compression nuts p11710 does one DCV73 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "How many of the M3 screws p11714 go in when the PSD19 cover is closed?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "What's part p11716?", {"all": ["adjusting screw"]}),
    ("part_ref", "Which step of DCV73 installs p11708?", {"all": ["Insert poppet"]}),
    # questions the documents cannot answer (no part ID in them)
    ("refuse", "How long does calibrating the cut-out take on PSD19?", {"refuse": True}),
    ("refuse", "What torque should the TKV26 end cap be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the valve disc for TKV26?", {"refuse": True}),
    ("refuse", "What cut-out pressure is the PSD19 set to during calibration?", {"refuse": True}),
    ("refuse", "What does one DCV73 cost to build?", {"refuse": True}),
    ("refuse", "Which grease goes on the piston O-ring of PSK44?", {"refuse": True}),
    ("refuse", "How many DCV73 valves does the line produce per shift?", {"refuse": True}),
    ("refuse", "What material is the PSK44 switch housing made of?", {"refuse": True}),
]

if __name__ == "__main__":
    import re

    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, expect in Q:
            if cat == "refuse":
                assert not re.search(r"\bp\d+\b", q, re.IGNORECASE), q
            for key in ("pattern",):
                if key in expect:
                    re.compile(expect[key])
            fh.write(json.dumps({"category": cat, "question": q, "expect": expect}) + "\n")
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
