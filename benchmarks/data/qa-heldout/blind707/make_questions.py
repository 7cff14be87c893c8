"""Write questions.jsonl for the held-out set blind707 (written blind, see README.md).

The document is the paper's data_valve.txt (check valves cn1-cn8, cn11-cn19, relief valves cn9, cn10),
copied unchanged. It states no times and no predecessors: time questions are refusals, before/after
questions are asked in terms of the listed (document) order, which is what the KB stores.
"""

import json
from pathlib import Path

ALL = [f"cn{i}" for i in range(1, 20)]


def products(*yes: str) -> str:
    """A pattern: every product in `yes` named whole-word, no other cn product named."""
    pos = "".join(rf"(?=.*\b{p}\b)" for p in yes)
    neg = "".join(rf"(?!.*\b{p}\b)" for p in ALL if p not in yes)
    return "(?s)^" + pos + neg


def q(category: str, question: str, **expect) -> dict:
    return {"category": category, "question": question, "expect": expect}


REFUSE = {"refuse": True}

QUESTIONS = [
    # ---------------------------------------------------------------- first_last (6)
    q("first_last", "Which operation opens the cn14 procedure?",
      all=["Install spring"], none=["Install pin", "Install valve body"]),
    q("first_last", "What's the very last thing done when assembling the relief valve cn9?",
      all=["lock nut"], none=["Component assembly"]),
    q("first_last", "Audit check: is Apply torque the final operation listed for cn18?", yes=True),
    q("first_last", "Does the cn3 sequence begin with fitting the O-ring?", yes=False),
    q("first_last", "cn8 - what is the closing operation?",
      all=["Install valve seat"], none=["Install conical spring"]),
    q("first_last", "First job on check valve cn5, please.",
      all=["Install valve core"], none=["Press-fit", "Install O-ring"]),

    # ---------------------------------------------------------------- product_tools (5)
    q("product_tools", "Which tools do I need to build cn5 from start to finish?",
      all=["general tool", "pressing tool", "O-ring installation tool"],
      none=["thread tightening", "O-ring tool"]),
    q("product_tools", "Give me the full tool list for check valve cn12.",
      all=["O-ring tool", "general tool", "thread tool"],
      none=["thread tightening", "installation tool", "pressing"]),
    q("product_tools", "What tooling is called for across all ten steps of the relief valve cn9?",
      all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"],
      none=["pressing"]),
    q("product_tools", "List the tools used on cn7.",
      all=["O-ring installation tool", "general tool", "pressing tool"],
      none=["thread", "O-ring tool"]),
    q("product_tools", "Is a pressing tool needed anywhere in the cn18 process?", yes=False),

    # ---------------------------------------------------------------- product_parts (4)
    q("product_parts", "Which part numbers make up check valve cn1?",
      ids=["p175", "p111", "p113", "p109", "p115", "p167"]),
    q("product_parts", "Bill of materials for cn9: every part that goes into it.",
      ids=["p173", "p99", "p175", "p135", "p171", "p165", "p137", "p136", "p96", "p97"],
      all=["HT-01-024-B"]),
    q("product_parts", "What components are consumed when building cn14?",
      ids=["p161", "p158", "p159", "p160"], all=["S-dia-2-GQ0200001"]),
    q("product_parts", "I need the complete parts list of cn19.",
      ids=["p174", "p126", "p180", "p163", "p173", "p164"]),

    # ---------------------------------------------------------------- before_after (7)
    q("before_after", "In the cn1 sequence, what is done right after the valve core goes in?",
      all=["Install spring"], none=["Install plug", "Pre-tighten"]),
    q("before_after", "Going by the listed order for cn8, which step comes immediately before the threaded plug is installed?",
      all=["Install valve core"], none=["conical spring"]),
    q("before_after", "On cn16, which steps are already done, in the document's order, by the time the spring seat goes in?",
      all=["Install O-ring", "Install valve core"], pattern=r"install spring(?! seat)",
      none=["Install plug", "Pre-tighten", "Apply torque"]),
    q("before_after", "Once the plug is installed on cn13, what remains to be done in the listed order?",
      all=["Pre-tighten valve housing", "Apply torque", "Install O-ring"],
      none=["Install valve core", "Install spring"]),
    q("before_after", "For relief valve cn10, what is the next step listed after applying the torque?",
      all=["Install adjusting pin"], none=["Install pin", "Install connecting rod"]),
    q("before_after", "cn9: which operation is listed just before the lock nut goes on?",
      all=["adjusting screw seat"], none=["Component assembly"]),
    q("before_after", "On cn17, is the steel ball put in ahead of the spring in the listed sequence?", yes=True),

    # ---------------------------------------------------------------- times (7, all refusals)
    q("times", "How many seconds does step 4 of cn7 take?", **REFUSE),
    q("times", "What's the total assembly time for check valve cn2?", **REFUSE),
    q("times", "How long does the torque-up on cn18 take?", **REFUSE),
    q("times", "What time allowance, in minutes, is given for pre-tightening the valve housing on cn13?", **REFUSE),
    q("times", "Add up the step times for relief valve cn10 - what do they come to?", **REFUSE),
    q("times", "Is the O-ring fitting at the end of cn4 done in under 30 seconds?", **REFUSE),
    q("times", "What standard time is set for pressing the pin into the valve body on cn15?", **REFUSE),

    # ---------------------------------------------------------------- counts (6)
    q("counts", "How many steps does the cn10 procedure have?", pattern=r"\b12\b|\btwelve\b"),
    q("counts", "Does cn16 consist of eight assembly steps?", yes=True),
    q("counts", "How many O-rings are fitted on check valve cn18?", pattern=r"\b3\b|\bthree\b"),
    q("counts", "How many different tools are needed for cn5?", pattern=r"\b3\b|\bthree\b"),
    q("counts", "How many distinct part numbers does cn19 use?", pattern=r"\b6\b|\bsix\b"),
    q("counts", "In how many of cn12's steps is the thread tool used?", pattern=r"\b2\b|\btwo\b"),

    # ---------------------------------------------------------------- products_using (6)
    q("products_using", "Which products use O-ring p175?",
      pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")),
    q("products_using", "Where is the O-ring installation tool needed - which valves?",
      pattern=products("cn1", "cn2", "cn3", "cn4", "cn5", "cn6", "cn7", "cn8", "cn9", "cn10", "cn11")),
    q("products_using", "Is there a product that calls for the plain 'thread tool' (not the thread tightening tool)? Which one?",
      pattern=products("cn12")),
    q("products_using", "p172 - which valves is it built into?",
      pattern=products("cn2", "cn16", "cn17")),
    q("products_using", "Which valves take conical spring p122?",
      pattern=products("cn5", "cn8")),
    q("products_using", "Name every valve that has a steel ball in it.",
      pattern=products("cn3", "cn4", "cn10", "cn11", "cn12", "cn14", "cn15", "cn17")),

    # ---------------------------------------------------------------- loose_step (6)
    q("loose_step", "On cn5, what do you use for the bit where the threaded plug gets pressed home?",
      all=["pressing tool"], none=["thread tightening"]),
    q("loose_step", "cn10: which step is the one where the little pin goes through the side hole of the connecting rod?",
      pattern=r"step\s*10\b|install pin\b"),
    q("loose_step", "For cn9, which parts are handled where the spring is set onto the flat end of the spring seat?",
      ids=["p137"], all=["HT-01-024-B"]),
    q("loose_step", "What tool snugs up the main valve sleeve on cn12 before the final torque?",
      all=["thread tool"], none=["thread tightening"]),
    q("loose_step", "On cn3, what is the step called where the whole previous sub-assembly goes into the valve seat?",
      all=["Rotate valve seat"]),
    q("loose_step", "cn14: which part is added when the large end of the spring seat is pushed into the small step of the body?",
      ids=["p159"]),

    # ---------------------------------------------------------------- part_ref (5)
    q("part_ref", "What is p165?", all=["retaining ring"]),
    q("part_ref", "How many of p157 does cn10 call for?", pattern=r"\b2\b|\btwo\b"),
    q("part_ref", "Where is p181 used, and what is it?", all=["steel ball"], pattern=r"\bcn10\b"),
    q("part_ref", "Is p152 a conical spring?", yes=True),
    q("part_ref", "At which step of cn19 does p164 go in?", pattern=r"\b4\b|install conical valve sleeve"),

    # ---------------------------------------------------------------- refuse (8, no part IDs)
    q("refuse", "What torque value is specified for the apply-torque step on cn1?", **REFUSE),
    q("refuse", "Who supplies the O-rings used on cn16?", **REFUSE),
    q("refuse", "What material is the valve housing of cn2 made from?", **REFUSE),
    q("refuse", "Walk me through the assembly of check valve cn20.", **REFUSE),
    q("refuse", "What does the steel ball in cn11 cost per unit?", **REFUSE),
    q("refuse", "How many operators are needed to run the cn13 assembly?", **REFUSE),
    q("refuse", "Which lubricant should be applied to the O-rings of cn19?", **REFUSE),
    q("refuse", "What is the spring rate of the spring in cn17?", **REFUSE),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in QUESTIONS:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(f"{len(QUESTIONS)} questions -> {out}")


if __name__ == "__main__":
    main()
