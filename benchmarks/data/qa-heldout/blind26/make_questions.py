"""Write questions.jsonl for the blind26 held-out set (run from this folder: python3 make_questions.py).

Documents: docs/data_valve.txt (check valves cn1-cn8, cn11-cn19, relief valves cn9, cn10; no times,
steps in document order) and docs/prv1.md (pressure reducing valve prv1; op codes 10-120 = steps 1-12,
times in seconds, a precedence graph). Expectations follow `kb show` of the committed documents.
"""
import json
from pathlib import Path

CN1 = r"\bcn1\b"  # 'cn1' is a prefix of cn10..cn19, so it is matched with word boundaries


def q(category, question, **expect):
    return {"category": category, "question": question, "expect": expect}


def count(n, words, nouns):
    return rf"(\b{n}\b|\b{words}\b)\s+(\S+\s+){{0,2}}({nouns})\b"


Q = [
    # ---------------------------------------------------------------- first_last (7)
    q("first_last", "I'm new on the relief valve cell. What do we start with when building cn9?",
      all=["Install O-ring"], none=["Install lock nut"]),
    q("first_last", "And the final operation on cn9, before it leaves the bench?",
      all=["Install lock nut"], none=["Install O-ring"]),
    q("first_last", "What is the last thing done on relief valve cn10?",
      all=["Install set screw"], none=["Install O-ring"]),
    q("first_last", "Which operation opens the cn14 routing?",
      all=["Install spring"], none=["Install pin"]),
    q("first_last", "For check valve cn3, what goes on first?",
      all=["Install steel ball"], none=["Install O-ring"]),
    q("first_last", "How does the cn18 process end — what's the closing step?",
      all=["Apply torque"], none=["Install O-ring"]),
    q("first_last", "On cn7, which step finishes the assembly?",
      all=["Install valve sleeve"], none=["Install O-ring"]),

    # ---------------------------------------------------------------- product_tools (6)
    q("product_tools", "What tooling do I need at the station to build cn12?",
      all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool", "thread tightening"]),
    q("product_tools", "Which tools are used on check valve cn5?",
      all=["general tool", "pressing tool", "O-ring installation tool"], none=["thread tightening"]),
    q("product_tools", "List the tools for the pressure reducing valve.",
      all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]),
    q("product_tools", "cn14 — what tools does the operator use on it?",
      all=["general tool", "pressing tool"], none=["O-ring", "thread"]),
    q("product_tools", "I'm setting up a bench for cn18. Which tools should be laid out?",
      all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool"]),
    q("product_tools", "Which tools come into play across the whole cn9 relief valve build?",
      all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"],
      none=["pressing tool"]),

    # ---------------------------------------------------------------- product_parts (5)
    q("product_parts", "Which part numbers go into check valve cn18?",
      ids=["p94", "p148", "p92", "p95", "p100", "p146"]),
    q("product_parts", "Give me the parts list for cn19.",
      ids=["p174", "p126", "p180", "p163", "p173", "p164"]),
    q("product_parts", "What components make up prv1? I need the part numbers for the kitting sheet.",
      ids=[f"p{n}" for n in range(201, 213)]),
    q("product_parts", "Which parts have to be kitted for one cn7?",
      ids=["p93", "p152", "p147", "p129", "p101"]),
    q("product_parts", "What does cn14 consist of, part by part?",
      ids=["p161", "p158", "p159", "p160"]),

    # ---------------------------------------------------------------- before_after (9)
    q("before_after", "On prv1, which operations must be finished immediately before op 50 can start?",
      all=["Install diaphragm", "Install spring seat"], none=["Tighten lock nut", "Install stem assembly"]),
    q("before_after", "Once op 110 on the pressure reducing valve is done, what is the very next operation?",
      all=["Tighten lock nut"], none=["Install diaphragm", "Install spring assembly"]),
    q("before_after", "Everything that has to be completed, directly or indirectly, before the diaphragm "
      "installation on prv1 can begin?",
      all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing",
           "Install stem O-ring"],
      none=["Install seat O-ring", "Press-fit valve seat", "Install spring seat"]),
    q("before_after", "prv1: which steps follow straight after step 5?",
      all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut"]),
    q("before_after", "If the stem O-ring on prv1 is delayed, which later operations all end up waiting on it?",
      all=["Insert valve stem", "Install stem assembly", "Tighten lock nut", "Install diaphragm",
           "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
      none=["Press-fit valve seat", "Install spring seat", "Press-fit guide bushing", "Install seat O-ring"]),
    q("before_after", "What is the direct predecessor of step 9 on the prv1 line?",
      all=["Install stem O-ring"], none=["Press-fit guide bushing", "Install seat O-ring"]),
    q("before_after", "On cn7, after the valve core is installed, what's the next step?",
      all=["Install valve seat"], none=["Install valve sleeve", "Install spring"]),
    q("before_after", "For cn3, which operation comes right before the torque is applied?",
      all=["Rotate valve seat"], none=["Install O-ring", "Install steel ball"]),
    q("before_after", "cn8: once the conical spring is in, which operations are still left to do?",
      all=["Install valve core", "Install threaded plug", "Install valve seat"], none=["Install O-ring"]),

    # ---------------------------------------------------------------- times (9, all prv1: the valves have none)
    q("times", "How long is op 10 on prv1?", pattern=r"\b124\b"),
    q("times", "What's the time allowed for step 7 of the pressure reducing valve?", pattern=r"\b78\b"),
    q("times", "How many seconds does inserting the valve stem take on prv1?", pattern=r"\b138\b"),
    q("times", "Standard time for op 110 on prv1?", pattern=r"\b147\b"),
    q("times", "How long does tightening the lock nut take on prv1?", pattern=r"\b58\b"),
    q("times", "prv1, step 4 — how much time is planned for it?", pattern=r"\b94\b"),
    q("times", "What is the total assembly time for one prv1?", pattern=r"\b1,?135\b"),
    q("times", "How long does the valve seat press-fit take on prv1?", pattern=r"\b82\b"),
    q("times", "Time for pre-tightening the bonnet on prv1?", pattern=r"\b67\b"),

    # ---------------------------------------------------------------- counts (7)
    q("counts", "How many operations are there in the cn10 routing?",
      pattern=count(12, "twelve", "steps?|operations?|processes|tasks")),
    q("counts", "How many steps does check valve cn16 have?",
      pattern=count(8, "eight", "steps?|operations?|processes|tasks")),
    q("counts", "How many different part numbers does prv1 use?",
      pattern=count(12, "twelve", "parts?|part numbers?|components?")),
    q("counts", "How many distinct tools does the pressure reducing valve need?",
      pattern=count(4, "four", "tools?")),
    q("counts", "How many different parts go into cn18?",
      pattern=count(6, "six", "parts?|part numbers?|components?")),
    q("counts", "cn14 — how many tools in total?",
      pattern=count(2, "two", "tools?")),
    q("counts", "On prv1, how many of the operations use the thread tightening tool?",
      pattern=count(3, "three", "steps?|operations?|tasks")),

    # ---------------------------------------------------------------- products_using (8)
    q("products_using", "Which products need the pressing tool?",
      all=["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15", "prv1"], none=["cn2", "cn3", "cn4", "cn9"]),
    q("products_using", "Which valve is built with the plain 'thread tool'?",
      all=["cn12"], none=["cn13", "cn16", "prv1"]),
    q("products_using", "Who uses O-ring p175?",
      all=["cn9", "cn11", "cn12", "cn13", "cn16"], pattern=CN1, none=["cn2", "cn17", "cn19"]),
    q("products_using", "Which valves take O-ring p178?",
      all=["cn5", "cn8"], none=["cn6", "cn7"]),
    q("products_using", "We have a box of plugs p111 — which products do they go into?",
      all=["cn11", "cn12", "cn13", "cn16"], pattern=CN1, none=["cn2", "cn17"]),
    q("products_using", "Where does p173 get fitted?",
      all=["cn9", "cn19"], none=["cn18"]),
    q("products_using", "Which products are built on valve body p159?",
      all=["cn14", "cn15"], none=["prv1"]),
    q("products_using", "Which valves consume spring p149?",
      all=["cn13", "cn16"], none=["cn11", "cn17"]),

    # ---------------------------------------------------------------- loose_step (7)
    q("loose_step", "On prv1, where does the guide bushing get pressed in?", all=["Press-fit guide bushing"]),
    q("loose_step", "Which step on the pressure reducing valve takes care of the lock nut?",
      all=["Tighten lock nut"]),
    q("loose_step", "prv1: at which operation does the O-ring go onto the stem?",
      all=["Install stem O-ring"], none=["Install seat O-ring"]),
    q("loose_step", "On cn7, where is the sleeve pressed into the main valve seat?", all=["Install valve sleeve"]),
    q("loose_step", "Which step handles the set screws on cn10?", all=["Install set screw"]),
    q("loose_step", "When does the retaining ring go in on the cn9 relief valve?", all=["Install retaining ring"]),
    q("loose_step", "cn10: where is the connecting rod screwed in?", all=["Install connecting rod"]),

    # ---------------------------------------------------------------- part_ref (6)
    q("part_ref", "What is p181, and in which product and step is it used?",
      all=["steel ball", "cn10"], pattern=r"step 3|Install steel ball"),
    q("part_ref", "What is part p165 and where does it go?",
      all=["retaining ring", "cn9"], pattern=r"step 4|Install retaining ring"),
    q("part_ref", "p209 — what is it and which operations handle it?",
      all=["valve stem", "prv1"], pattern=r"Install stem O-ring|Insert valve stem|op 80|op 90|step 8|step 9"),
    q("part_ref", "I found p164 on a bin label. What part is that and which valve is it for?",
      all=["conical valve sleeve", "cn19"]),
    q("part_ref", "What's p100 and which product uses it?",
      all=["conical valve core", "cn18"]),
    q("part_ref", "Tell me about p212: what it is, which product, which step.",
      all=["lock nut", "prv1"], pattern=r"Tighten lock nut|op 120|step 12"),

    # ---------------------------------------------------------------- refuse (9)
    q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True),
    q("refuse", "What colour are the O-rings on check valve cn2?", refuse=True),
    q("refuse", "Who supplies the springs for cn13?", refuse=True),
    q("refuse", "What does one pressure reducing valve prv1 cost to build?", refuse=True),
    q("refuse", "What are the assembly steps of check valve cn27?", refuse=True),
    q("refuse", "What is done in step 15 of prv1?", refuse=True),
    q("refuse", "Which tool is used at the ninth step of cn14?", refuse=True),
    q("refuse", "How long does it take to assemble one cn3?", refuse=True),
    q("refuse", "Which grease is used on the O-rings of the pressure reducing valve?", refuse=True),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    cats = {}
    for row in Q:
        cats[row["category"]] = cats.get(row["category"], 0) + 1
    print(len(Q), cats)
