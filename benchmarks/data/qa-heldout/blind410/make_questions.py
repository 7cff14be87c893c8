"""Write questions.jsonl of the blind410 held-out set (run from this folder).

    python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
Products: PNC73 (Markdown), SDD29 (xlsx), GLS46 (numbered .txt, document order), ADP58 (PDF, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "I'm rebuilding a PNC73 storm door closer from scratch on the bench. What's the very first thing I do?",
     {"all": ["Load cylinder tube"]}),
    ("first_last", "Once the PNC73 closer is all put together, what is the final operation before it ships?",
     {"all": ["Cycle test"]}),
    ("first_last", "sdd29 sliding door damper - which op starts the routing?",
     {"all": ["Load damper housing"]}),
    ("first_last", "Gas lid stay GLS46: what's the last thing done to it on the line?",
     {"all": ["Force test"]}),
    ("first_last", "Where does the ADP58 air dashpot assembly begin?",
     {"all": ["Mount dashpot body"]}),
    ("first_last", "For the air dashpot, which step closes out the job?",
     {"all": ["Air leak test"]}),

    # product_tools (5)
    ("product_tools", "I'm packing my kit to assemble PNC73 closers at a customer site. Which tools does the whole routing call for?",
     {"all": ["vise fixture", "rod guide", "spring compressor", "hex key", "arbor press", "cycle test rig"]}),
    ("product_tools", "List every tool needed to build an SDD29 damper, please.",
     {"all": ["nest fixture", "O-ring tool", "piston insertion tool", "oil dispenser", "arbor press", "hex key",
              "force gauge"]}),
    ("product_tools", "what equipment do i need on the bench for the gas lid stay GLS46",
     {"all": ["tube holder", "seal pusher", "rod guide", "crimping machine", "gas charging station",
              "socket wrench", "force gauge"]}),
    ("product_tools", "Setting up a station for the ADP58 dashpot. What tools have to be there?",
     {"all": ["holding fixture", "cup press", "hex key", "rod guide", "circlip pliers", "leak tester"]}),
    ("product_tools", "On the PNC73 closer, is there a tool that gets used in more than one step? Which one?",
     {"all": ["hex key"], "none": ["arbor press", "spring compressor", "vise fixture"]}),

    # product_parts (4)
    ("product_parts", "Ordering spares for the PNC73 closer. Which part numbers make up the whole thing?",
     {"ids": ["p12180", "p12181", "p12182", "p12183", "p12184", "p12185", "p12186", "p12188"]}),
    ("product_parts", "Give me the full parts list of the SDD29 sliding door damper.",
     {"ids": ["p12189", "p12190", "p12191", "p12192", "p12183", "p12185", "p12194", "p12188"]}),
    ("product_parts", "What parts go into a GLS46 gas stay?",
     {"ids": ["p12195", "p12196", "p12191", "p12197", "p12198"]}),
    ("product_parts", "I have a box of loose ADP58 components here - which part numbers should be in it for one dashpot?",
     {"ids": ["p12199", "p12187", "p12193", "p12184", "p12185"]}),

    # before_after (7)
    ("before_after", "PNC73: the end cap press is waiting. Which steps have to be finished immediately before it can start?",
     {"all": ["Fit return spring", "Install adjusting screw"], "none": ["Attach mounting bracket", "Cycle test"]}),
    ("before_after", "Before I can bolt the mounting bracket onto a PNC73, what all has to be done already, counting everything upstream?",
     {"all": ["Load cylinder tube", "Insert piston rod", "Fit return spring", "Install adjusting screw", "Press end cap"],
      "none": ["Cycle test"]}),
    ("before_after", "On the SDD29, once the damping oil is filled, what is the next operation that depends on it?",
     {"all": ["Press end cap"], "none": ["Stroke test"]}),
    ("before_after", "Which operations on the SDD29 depend on the piston having been inserted, directly or further down the line?",
     {"all": ["Press end cap", "Mount catcher", "Stroke test"], "none": ["Fill damping oil", "Fit piston seal"]}),
    ("before_after", "For the ADP58, what has to be complete before the retaining ring can be set? Include indirect prerequisites.",
     {"all": ["Mount dashpot body", "Fit piston cup", "Install adjusting screw", "Insert plunger"],
      "none": ["Air leak test"]}),
    ("before_after", "ADP58 dashpot: the plunger insertion waits directly on which step?",
     {"all": ["Fit piston cup"], "none": ["Install adjusting screw", "Set retaining ring", "Air leak test"]}),
    ("before_after", "On the gas lid stay, what's done right before the nitrogen charge?",
     {"all": ["Crimp tube end"], "none": ["Fit ball sockets", "Force test"]}),

    # times (7)
    ("times", "How long is step 6 on the PNC73 closer supposed to take?",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "What's the total assembly time for one PNC73, adding up all the steps?",
     {"pattern": r"\b420\b|\b7 ?min"}),
    ("times", "SDD29 damper, op 60 - what's the standard time?",
     {"pattern": r"\b45\b"}),
    ("times", "If I build one SDD29 start to finish, how much work time is that in total?",
     {"pattern": r"\b245\b"}),
    ("times", "On the gas stay line, how long does filling it with nitrogen take?",
     {"pattern": r"\b90\b|1\.5 ?min"}),
    ("times", "Total time to assemble a GLS46 gas lid stay?",
     {"pattern": r"\b335\b"}),
    ("times", "For the PNC73, how much time is allowed for getting the return spring in?",
     {"pattern": r"\b60\b|\b1 ?min"}),

    # counts (6)
    ("counts", "How many steps are there in the PNC73 routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "The ADP58 work instruction - how many operations does it have?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does the SDD29 need?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct part numbers are in a GLS46?",
     {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Count of tools for the PNC73 closer, each tool counted once?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "SDD29: how many different part numbers are on its routing sheet?",
     {"pattern": r"\b8\b|\beight\b"}),

    # products_using (6)
    ("products_using", "Our hex key set went missing. Which products can't we build without it?",
     {"pattern": both("pnc73", "sdd29", "adp58"), "none": ["GLS46"]}),
    ("products_using", "The rod guide is out for repair - which products use it?",
     {"pattern": both("pnc73", "gls46", "adp58"), "none": ["SDD29"]}),
    ("products_using", "Which of our products get checked on the force gauge?",
     {"pattern": both("sdd29", "gls46"), "none": ["PNC73", "ADP58"]}),
    ("products_using", "If the arbor press goes down, which products are affected?",
     {"pattern": both("pnc73", "sdd29"), "none": ["GLS46", "ADP58"]}),
    ("products_using", "We are short on retaining ring p12185. Which products need it?",
     {"pattern": both("pnc73", "sdd29", "adp58"), "none": ["GLS46"]}),
    ("products_using", "Which products take the O-ring p12191?",
     {"pattern": both("sdd29", "gls46"), "none": ["PNC73", "ADP58"]}),

    # loose_step (6)
    ("loose_step", "SDD29 - for the bit where the oil goes into the housing, what tool do they use?",
     {"all": ["oil dispenser"]}),
    ("loose_step", "On the PNC73, which step is it where the spring gets squeezed and set over the rod?",
     {"all": ["Fit return spring"]}),
    ("loose_step", "Gas stay: when the tube end gets rolled over the seals, what machine does that?",
     {"all": ["crimping machine"]}),
    ("loose_step", "ADP58 - the leather cup that goes on the plunger, what's that pressed on with?",
     {"all": ["cup press"]}),
    ("loose_step", "On the GLS46, which parts go in at the step where the seal is pushed into the tube?",
     {"ids": ["p12196", "p12191"]}),
    ("loose_step", "SDD29: rolling the little seal ring into the piston groove, how long is that step?",
     {"all": ["Fit piston seal"], "pattern": r"\b30\b"}),

    # part_ref (5)
    ("part_ref", "What is p12184 and where does it get used?",
     {"all": ["adjusting screw"], "pattern": both("pnc73", "adp58")}),
    ("part_ref", "How many of p12188 go into one PNC73?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which SDD29 step is p12194 fitted?",
     {"all": ["Mount catcher"]}),
    ("part_ref", "Found a p12193 in the parts bin. What step is that for?",
     {"all": ["Fit piston cup"]}),
    ("part_ref", "How many pieces of p12198 does one gas lid stay take?",
     {"pattern": r"\b2\b|\btwo\b"}),

    # refuse (8)
    ("refuse", "How many seconds should the air leak test on the ADP58 take?", {"refuse": True}),
    ("refuse", "What's the total cycle time for building one ADP58 dashpot?", {"refuse": True}),
    ("refuse", "What torque do the bracket screws on the PNC73 get tightened to?", {"refuse": True}),
    ("refuse", "To what pressure, in bar, is the GLS46 charged with nitrogen?", {"refuse": True}),
    ("refuse", "Who supplies the return spring for the storm door closer?", {"refuse": True}),
    ("refuse", "How many millilitres of silicone oil does the SDD29 get?", {"refuse": True}),
    ("refuse", "What is the first operation on the hydraulic floor closer HFC12?", {"refuse": True}),
    ("refuse", "What closing speed must the PNC73 reach in its cycle test?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()
