"""Write questions.jsonl of the blind249 held-out set (run from this folder)."""

import json
from pathlib import Path

SBH8_TOOLS = ["handle fixture", "motor press", "battery jig", "soldering iron", "torque driver", "seal press",
              "vibration tester"]
RBH2_TOOLS = ["handle fixture", "motor press", "gear press", "battery jig", "torque driver", "seal press",
              "run-in bench"]
ICB3_TOOLS = ["assembly nest", "coil press", "torque driver", "soldering iron", "cable hook", "snap fixture",
              "charge tester"]
TCC5_TOOLS = ["case fixture", "coil press", "socket press", "soldering iron", "charge tester"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the SBH8 handle?", {"all": ["Load handle shell"]}),
    ("first_last", "How does the rotary handle RBH2 end - what's the final operation?", {"all": ["Run-in test"]}),
    ("first_last", "which op starts off the ICB3 charging base", {"all": ["Place base housing"]}),
    ("first_last", "Last step on the travel charger case TCC5?", {"all": ["Charging test"]}),
    ("first_last", "What do we finish the sonic handle SBH8 with?", {"all": ["Vibration test"]}),
    ("first_last", "On RBH2, what operation comes first?", {"all": ["Load chassis"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build a complete SBH8?", {"all": SBH8_TOOLS}),
    ("product_tools", "Can you list all the tooling for the RBH2 rotary handle?", {"all": RBH2_TOOLS}),
    ("product_tools", "What tools are used across the whole ICB3 routing?", {"all": ICB3_TOOLS}),
    ("product_tools", "tools needed for the TCC5 case?", {"all": TCC5_TOOLS}),
    ("product_tools", "Do we need a soldering iron anywhere on the rotary handle RBH2?", {"yes": False}),
    # product_parts
    ("product_parts", "Give me the full parts list for SBH8.",
     {"ids": ["p2980", "p2981", "p2982", "p2983", "p2984", "p2985", "p2986"]}),
    ("product_parts", "What parts go into one RBH2?", {"ids": ["p2998", "p2992", "p2997", "p2982", "p2985", "p2986"]}),
    ("product_parts", "Which part numbers do I have to stock to build the ICB3 charging base?",
     {"ids": ["p2987", "p2988", "p2989", "p2990", "p2985", "p2991", "p2993"]}),
    ("product_parts", "What components make up the TCC5 travel case?", {"ids": ["p2994", "p2988", "p2995", "p2996"]}),
    # before_after
    ("before_after", "What has to be finished before the motor leads get soldered on the SBH8?",
     {"all": ["Insert sonic motor", "Fit battery"], "none": ["Mount control board", "Vibration test"]}),
    ("before_after", "On the ICB3, what comes right after the coil leads are soldered?",
     {"all": ["Snap top cover"], "none": ["Place base housing", "Insert charging coil"]}),
    ("before_after", "For ICB3, everything that must be done, all the way back, before the top cover can be snapped on?",
     {"all": ["Place base housing", "Insert charging coil", "Fit ferrite plate", "Mount driver board",
              "Solder coil leads", "Route mains cable"], "none": ["Charging test"]}),
    ("before_after", "I've just fitted the USB-C socket on a TCC5. What's the next operation?",
     {"all": ["Solder socket leads"], "none": ["Mount case shell"]}),
    ("before_after", "Can the ferrite plate go in on the ICB3 before the driver board has been mounted?", {"yes": True}),
    ("before_after", "On RBH2, what needs doing before the battery goes in?",
     {"all": ["Load chassis", "Insert DC motor", "Fit oscillating gear"],
      "none": ["Screw chassis into handle", "Run-in test"]}),
    ("before_after", "What follows pressing the end cap on the SBH8?",
     {"all": ["Vibration test"], "none": ["Mount control board", "Solder motor leads"]}),
    # times
    ("times", "How long does step 3 of SBH8 take?", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "How long is the whole SBH8 build, all steps added up?", {"pattern": r"\b365\b"}),
    ("times", "What's the total assembly time for one ICB3 base?", {"pattern": r"\b320\b"}),
    ("times", "What time is allowed for routing the mains cable on the ICB3?", {"pattern": r"\b50\b"}),
    ("times", "How many seconds does the run-in test on RBH2 take?", {"pattern": r"\b90\b"}),
    ("times", "RBH2 start to finish - how long in total?", {"pattern": r"\b310\b"}),
    ("times", "What's the time for putting the oscillating gear on, on the rotary handle?",
     {"pattern": r"\b60\b|\b1 ?min"}),
    # counts
    ("counts", "How many steps are in the ICB3 routing?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers go into a TCC5?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different tools does the SBH8 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many M2 screws does one RBH2 take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "how many operations does the travel charger case have", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Count of distinct tools for the TCC5?", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["SBH8", "ICB3", "RBH2"], "none": ["TCC5"]}),
    ("products_using", "Which products use the charging coil p2988?", {"all": ["ICB3", "TCC5"], "none": ["SBH8", "RBH2"]}),
    ("products_using", "Which builds need the soldering iron?", {"all": ["SBH8", "ICB3", "TCC5"], "none": ["RBH2"]}),
    ("products_using", "What products take the Li-ion battery?", {"all": ["SBH8", "RBH2"], "none": ["ICB3", "TCC5"]}),
    ("products_using", "Which of our products go through the charge tester?",
     {"all": ["ICB3", "TCC5"], "none": ["SBH8", "RBH2"]}),
    ("products_using", "Which products is the seal press used on?", {"all": ["SBH8", "RBH2"], "none": ["ICB3", "TCC5"]}),
    # loose_step
    ("loose_step", "On SBH8, which step is the one where the seal and cap get pushed into the bottom of the shell?",
     {"pattern": r"Press end cap|step 6"}),
    ("loose_step", "In the ICB3 routing, what tool do they use when the cable gets clipped into its channel?",
     {"all": ["cable hook"]}),
    ("loose_step", "On RBH2, the step that puts the gear on the motor shaft - what tool does it use?",
     {"all": ["gear press"]}),
    ("loose_step", "TCC5: the bit where the lid goes on, which step number is that?", {"pattern": r"\b5\b"}),
    ("loose_step", "How long does the ICB3 step that puts the ferrite under the coil take?", {"pattern": r"\b25\b"}),
    ("loose_step", "SBH8: what parts go in at the point where the PCB gets screwed down?", {"ids": ["p2983", "p2985"]}),
    # part_ref
    ("part_ref", "What is p2997?", {"all": ["oscillating gear"]}),
    ("part_ref", "How many of p2985 go into the ICB3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "what's part p2984 for", {"all": ["seal"]}),
    ("part_ref", "In which step is p2995 fitted?", {"all": ["USB-C socket"]}),
    ("part_ref", "What's p2991 and which product needs it?", {"all": ["mains cable", "ICB3"]}),
    # refuse
    ("refuse", "What torque should the driver be set to for the SBH8 board screws?", {"refuse": True}),
    ("refuse", "Who supplies the Li-ion battery?", {"refuse": True}),
    ("refuse", "What soldering iron temperature do we use on the ICB3 coil leads?", {"refuse": True}),
    ("refuse", "How long does the charging test on the TCC5 take?", {"refuse": True}),
    ("refuse", "How much does one SBH8 handle cost to build?", {"refuse": True}),
    ("refuse", "What IP rating does the ICB3 charging base have?", {"refuse": True}),
    ("refuse", "How many RBH2 handles do we make per shift?", {"refuse": True}),
    ("refuse", "What charging current should a good ICB3 show on the tester?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
