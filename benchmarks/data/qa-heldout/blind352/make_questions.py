"""Write questions.jsonl of the blind352 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


RPK4_TOOLS = ["pedal fixture", "rubber mallet", "snap ring pliers", "torque driver", "cable threader",
              "crimping tool", "pull gauge"]
TPP2_TOOLS = ["pedal fixture", "arbor press", "rubber mallet", "spring hook", "torque driver", "crimping tool",
              "pad roller", "travel gauge"]
SKB6_TOOLS = ["bonding jig", "blade gauge", "arbor press", "needle-nose pliers", "nut driver", "sealant gun",
              "pull gauge"]
SSL5_TOOLS = ["deck fixture", "cable threader", "rubber mallet", "hex key", "torque driver"]

Q = [
    # first_last
    ("first_last", "Setting up to build a batch of RPK4 rudder pedals. What's the very first thing I do?",
     {"all": ["Clamp foot-brace rail"]}),
    ("first_last", "Toe-pivot pedal TPP2 is nearly done, what's the final operation before it leaves the bench?",
     {"all": ["Pedal travel test"]}),
    ("first_last", "skeg box SKB6 - which job comes first", {"all": ["Set box shell"]}),
    ("first_last", "What do we finish the SKB6 skeg box off with?", {"all": ["Deployment check"]}),
    ("first_last", "On the SSL5 slider control, which operation closes out the build?",
     {"all": ["Adjust slider friction"]}),
    ("first_last", "Where does assembly of the TPP2 start?", {"all": ["Mount base bracket"]}),
    # product_tools
    ("product_tools", "I'm stocking the station for RPK4. What tools will I need altogether?",
     {"all": RPK4_TOOLS, "none": ["arbor press", "hex key"]}),
    ("product_tools", "New operator on the toe-pivot pedal line wants the full list of tools for TPP2, can you give it?",
     {"all": TPP2_TOOLS, "none": ["snap ring pliers", "pull gauge"]}),
    ("product_tools", "tool list for the SKB6 skeg box please", {"all": SKB6_TOOLS, "none": ["torque driver"]}),
    ("product_tools", "Before I start on the SSL5 slider, which tools should be on the bench?",
     {"all": SSL5_TOOLS, "none": ["pull gauge", "crimping tool"]}),
    ("product_tools", "Our arbor press is out for repair. Do I need it anywhere on the RPK4 pedal?", {"yes": False}),
    # product_parts
    ("product_parts", "Pulling a kit for one RPK4, which part numbers go into it?",
     {"ids": ["p11220", "p11221", "p11222", "p11223", "p11224", "p11225", "p11226"]}),
    ("product_parts", "What parts make up the TPP2 toe-pivot pedal?",
     {"ids": ["p11224", "p11225", "p11226", "p11227", "p11228", "p11229", "p11230", "p11231", "p11232"]}),
    ("product_parts", "Which parts do I have to get from stores to build one SKB6 skeg box?",
     {"ids": ["p11233", "p11234", "p11235", "p11236", "p11237"]}),
    ("product_parts", "All the parts for the skeg slider control SSL5?",
     {"ids": ["p11224", "p11236", "p11238", "p11239"]}),
    # before_after
    ("before_after", "On the RPK4, before I can crimp the cable ferrule, what has to be finished?",
     {"all": ["Screw on pedal plate", "Thread rudder cable"], "none": ["Fit lock lever", "Function check"]}),
    ("before_after", "RPK4 again: once the lock lever is fitted, what is waiting on it?",
     {"all": ["Function check"], "none": ["Crimp cable ferrule", "Screw on pedal plate", "Thread rudder cable"]}),
    ("before_after", "TPP2 - which ops can't start until the pivot axle is in?",
     {"all": ["Hook return spring", "Attach rudder cable", "Apply grip pad"],
      "none": ["Mount base bracket", "Press pivot bushings"]}),
    ("before_after", "Doing the TPP2 pedal. Does the grip pad have to go on before the cable ferrule gets crimped?",
     {"yes": False}),
    ("before_after", "Everything that has to be done, all the way back, before the pedal travel test on TPP2?",
     {"all": ["Mount base bracket", "Press pivot bushings", "Insert pivot axle", "Hook return spring",
              "Attach rudder cable", "Crimp cable ferrule", "Apply grip pad"]}),
    ("before_after", "SSL5: after I've clamped the cable to the knob, what's the next operation?",
     {"all": ["Screw housing to deck"], "none": ["Fix slider housing", "Insert control cable", "Fit slider knob"]}),
    ("before_after", "On the skeg box, what do I need to have done before I press the pivot pin in?",
     {"all": ["Set box shell", "Insert skeg blade"],
      "none": ["Connect control cable", "Secure guide tube", "Seal box flange", "Deployment check"]}),
    # times
    ("times", "Adding up all the steps, how long does one RPK4 pedal take?", {"pattern": r"\b435\b|\b7\.25\b"}),
    ("times", "What time is allowed for step 4 on the RPK4?", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "How long is op 80 on the TPP2 routing?", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "On the toe pedal, how long for the bit where the ferrule gets squeezed onto the cable?",
     {"pattern": r"\b30\s*(s\b|sec)|\b0\.5\s*min"}),
    ("times", "Slider control SSL5: how many seconds does pushing the control cable through the housing take?",
     {"pattern": r"\b35\b"}),
    ("times", "What's the total assembly time for the SSL5, start to finish?", {"pattern": r"\b215\b"}),
    ("times", "Planning the shift: how much time in total does a TPP2 take to build?",
     {"pattern": r"\b480\b|\b8 ?min"}),
    # counts
    ("counts", "How many operations are in the RPK4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Count of steps on the toe-pivot pedal TPP2?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps does the slider control SSL5 have?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers does the TPP2 use?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many different tools does the SSL5 need?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many tools are there on the RPK4 tool list?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?",
     {"pattern": prods("RPK4", "TPP2", "SSL5"), "none": ["SKB6"]}),
    ("products_using", "The arbor press is booked out this week. Which products does that hold up?",
     {"pattern": prods("TPP2", "SKB6"), "none": ["RPK4", "SSL5"]}),
    ("products_using", "We're low on p11224. Which builds take it?",
     {"pattern": prods("RPK4", "TPP2", "SSL5"), "none": ["SKB6"]}),
    ("products_using", "Which products need the skeg control cable?",
     {"pattern": prods("SKB6", "SSL5"), "none": ["RPK4", "TPP2"]}),
    ("products_using", "What products is the crimping tool used on?",
     {"pattern": prods("RPK4", "TPP2"), "none": ["SKB6", "SSL5"]}),
    ("products_using", "The pull gauge needs calibrating. Which products use it?",
     {"pattern": prods("RPK4", "SKB6"), "none": ["TPP2", "SSL5"]}),
    # loose_step
    ("loose_step", "On the skeg box, which step is the one where the sealant goes round the edge?",
     {"all": ["Seal box flange"]}),
    ("loose_step", "TPP2: what tool do I use for the bit where the bushings get pushed into the bracket?",
     {"all": ["arbor press"]}),
    ("loose_step", "For the RPK4, where the lock lever gets snapped in, which tool is that?",
     {"all": ["snap ring pliers"]}),
    ("loose_step", "SSL5, when the knob gets snapped onto the rail, which part goes on?", {"ids": ["p11239"]}),
    ("loose_step", "Which operation on the skeg box has me hooking the cable's Z-bend into the blade?",
     {"all": ["Connect control cable"]}),
    ("loose_step", "Toe pedal: the non-slip pad that gets rolled on, what does that step have to wait for?",
     {"all": ["Insert pivot axle"], "none": ["Hook return spring", "Attach rudder cable", "Pedal travel test"]}),
    # part_ref
    ("part_ref", "What is p11231 for?", {"all": ["return spring"]}),
    ("part_ref", "How many of part p11237 do I need per SKB6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Found a bag marked p11226 on the bench. What is it and which step on the RPK4 uses it?",
     {"all": ["ferrule", "Crimp cable ferrule"]}),
    ("part_ref", "Which step on the slider control uses p11238?", {"all": ["Fix slider housing"]}),
    ("part_ref", "what's p11234", {"all": ["skeg blade"]}),
    # refuse
    ("refuse", "How long does it take to assemble one SKB6 skeg box?", {"refuse": True}),
    ("refuse", "What torque should the driver be set to for the pedal plate screws on the RPK4?", {"refuse": True}),
    ("refuse", "Which brand of sealant goes on the skeg box flange?", {"refuse": True}),
    ("refuse", "What's the last step on the RPK9 pedal?", {"refuse": True}),
    ("refuse", "Who supplies the rudder cable?", {"refuse": True}),
    ("refuse", "In the RPK4 function check, what is the rated load I pull the cable to, in newtons?",
     {"refuse": True}),
    ("refuse", "What colour is the grip pad on the TPP2?", {"refuse": True}),
    ("refuse", "What length should the control cable be cut to for the SSL5?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
