"""Write questions.jsonl for the held-out set blind347 (written blind; see README.md).

Documents: docs/prv1.md (pressure reducing valve, times and After column) and docs/data_valve.txt
(check / relief valves cn1-cn19, document order, no times). Expectations follow `kb show <ID> --json`.
"""
import json
from pathlib import Path

PRODUCTS = ["prv1"] + [f"cn{i}" for i in range(1, 20)]


def products(*names):
    """A pattern: every named product appears as a whole word, no other product of the set does."""
    others = [p for p in PRODUCTS if p not in names]
    head = "^(?![\\s\\S]*\\b(?:" + "|".join(others) + ")\\b)"
    return head + "".join(f"(?=[\\s\\S]*\\b{n}\\b)" for n in names)


def secs(n, alt=None):
    """Seconds as a whole number, optionally also a minute form."""
    return f"\\b{n}\\b" + (f"|{alt}" if alt else "")


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (valve document: document order)
q("first_last", "what's the very first thing you do when building cn3?", all=["steel ball"], none=["O-ring", "torque"])
q("first_last", "Last job on the cn9 relief valve before it's done?", all=["lock nut"], none=["adjusting screw seat"])
q("first_last", "cn10 - which operation finishes it off?", all=["set screw"], none=["adjusting pin", "connecting rod"])
q("first_last", "I'm starting on a cn7, what do I do first?", all=["O-ring"], none=["conical spring", "pressing"])
q("first_last", "What's the final step for the cn14 check valve?", pattern="\\bpin\\b", none=["steel ball", "spring seat"])
q("first_last", "how does cn5 end, what's the closing operation", all=["O-ring"], none=["valve core"])

# ---- product_tools
q("product_tools", "What tools should I have at my bench to build a prv1?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"], none=["O-ring installation tool", "thread tool"])
q("product_tools", "Which tools get used on cn12, all of them please",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing", "installation"])
q("product_tools", "list the tooling for the cn7 valve",
  all=["O-ring installation tool", "general tool", "pressing tool"], none=["O-ring tool", "thread"])
q("product_tools", "For cn14, what tools do I need to grab?", all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "Every tool needed across the whole cn9 relief valve job?",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"], none=["pressing"])

# ---- product_parts (exact part-ID sets)
q("product_parts", "Give me the full parts list for prv1 with part numbers.", ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "what part numbers go into a cn1?", ids=["p175", "p111", "p113", "p109", "p115", "p167"])
q("product_parts", "Which parts do I pull from stores to build one cn6?", ids=["p119", "p123", "p117", "p121", "p170"])
q("product_parts", "All the components of cn18, numbers please", ids=["p94", "p148", "p92", "p95", "p100", "p146"])

# ---- before_after (prv1: its After column; valves: document order)
q("before_after", "On the prv1, what has to be done just before I tighten the lock nut?",
  all=["stem assembly"], none=["Install diaphragm", "Apply torque"])
q("before_after", "Once the spring assembly and bonnet are on the prv1, what can I do straight after?",
  all=["Pre-tighten", "torque"], none=["lock nut", "Install diaphragm"])
q("before_after", "Before I can put the diaphragm on a prv1, what all has to be finished first?",
  all=["stem O-ring", "Insert valve stem", "guide bushing", "stem assembly", "lock nut"],
  none=["seat O-ring", "Press-fit valve seat", "spring seat", "bonnet"])
q("before_after", "Does the valve seat have to be pressed into the body before the diaphragm goes in on prv1?", yes=False)
q("before_after", "prv1: has the o-ring on the stem got to be fitted before the bonnet gets torqued?", yes=True)
q("before_after", "cn1 - once the spring's dropped in, what comes next?", all=["plug"], none=["Pre-tighten", "torque"])
q("before_after", "On cn10, what do I do right before sliding the adjusting pin over the rod?",
  all=["torque"], none=["Install pin", "set screw"])
q("before_after", "After the plug is in on cn13, which steps are still left to do?",
  all=["Pre-tighten", "torque", "O-ring"], none=["valve core", "Install spring"])

# ---- times (prv1 only; seconds as stored)
q("times", "How long does pushing the valve stem into the core take on prv1?", pattern=secs(138, "2\\s*min\\w*\\s*(and\\s*)?18\\s*s"))
q("times", "prv1 op 100, how many seconds is that?", pattern=secs(102, "1\\s*min\\w*\\s*(and\\s*)?42\\s*s"))
q("times", "whats the time for getting the little seal into the seat groove on prv1", pattern=secs(124, "2\\s*min\\w*\\s*(and\\s*)?4\\s*s"))
q("times", "If one person did every step of a prv1 on their own, how long would that take in total?",
  pattern=secs("1,?135", "18\\s*min\\w*\\s*(and\\s*)?55\\s*s|18[.,]9\\d*\\s*min"))
q("times", "Which step on the prv1 takes the longest, and how long is it?", all=["stem assembly"], pattern=secs(147, "2\\s*min\\w*\\s*(and\\s*)?27\\s*s"))
q("times", "How much time is spent cranking the bonnet up to its final torque on prv1?", pattern=secs(78, "1\\s*min\\w*\\s*(and\\s*)?18\\s*s"))
q("times", "prv1 bonnet: pre-tightening plus the final torque, together how long?", pattern=secs(145, "2\\s*min\\w*\\s*(and\\s*)?25\\s*s"))

# ---- counts
q("counts", "How many operations are in the prv1 routing?", pattern="\\b12\\b|\\btwelve\\b")
q("counts", "how many steps does the cn9 build have", pattern="\\b10\\b|\\bten\\b")
q("counts", "Number of steps for cn16?", pattern="\\b8\\b|\\beight\\b")
q("counts", "How many different tools does a prv1 need?", pattern="\\b4\\b|\\bfour\\b")
q("counts", "How many set screws go into one cn10?", pattern="\\b2\\b|\\btwo\\b")
q("counts", "cn18 - how many o-rings am I fitting in total?", pattern="\\b3\\b|\\bthree\\b")

# ---- products_using
q("products_using", "Which of our valves need the pressing tool at some point?",
  pattern=products("prv1", "cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"))
q("products_using", "Is there any product whose instructions just say 'thread tool'? Which one?", pattern=products("cn12"))
q("products_using", "where does O-ring p175 get used - which products?", pattern=products("cn1", "cn9", "cn11", "cn12", "cn13", "cn16"))
q("products_using", "Which products have a lock nut in them?", pattern=products("prv1", "cn9"))
q("products_using", "What valves take a conical spring?", pattern=products("cn5", "cn6", "cn7", "cn8", "cn10"))
q("products_using", "Plug p110 - what do we build with it?", pattern=products("cn2", "cn17"))

# ---- loose_step
q("loose_step", "On prv1, what tool do I use when I'm pushing the bushing into the body?",
  all=["pressing tool"], none=["general tool", "O-ring tool", "thread"])
q("loose_step", "Which part numbers do I need for the job where the stem of a prv1 gets its seal put on?", ids=["p208", "p209"])
q("loose_step", "cn10, the bit where the small pin goes through the side hole of the rod - what tool is that?",
  all=["general tool"], none=["pressing", "thread"])
q("loose_step", "What do I use to get the retaining ring into its groove on cn9?",
  all=["O-ring installation tool"], none=["general tool", "thread"])
q("loose_step", "On cn8, which step number is the one where you put the threaded plug on and push it down by hand?",
  all=["threaded plug"], pattern="\\b(4|four|fourth)\\b")
q("loose_step", "cn3: when the spring and plug lot gets fitted into the seat, which tool is that done with?",
  all=["general tool"], none=["thread", "pressing"])

# ---- part_ref
q("part_ref", "what is p211?", all=["guide bushing"])
q("part_ref", "How many of p157 do I need?", pattern="\\b2\\b|\\btwo\\b")
q("part_ref", "what's p210 for", all=["valve core"])
q("part_ref", "Which step is part p143 used in?", all=["conical spring"])
q("part_ref", "I've got a p165 in my hand, what is it?", all=["retaining ring"])

# ---- refuse (the documents cannot answer; no part ID in the question)
q("refuse", "How long does it take to put the steel ball into a cn3?", refuse=True)
q("refuse", "What's the total build time for cn10?", refuse=True)
q("refuse", "What torque value, in newton metres, does the prv1 bonnet get tightened to?", refuse=True)
q("refuse", "Who supplies the diaphragm for prv1?", refuse=True)
q("refuse", "how many seconds is the torque step on cn18", refuse=True)
q("refuse", "What grease should I put on the o-rings for cn1?", refuse=True)
q("refuse", "How many steps does the cn20 valve have?", refuse=True)
q("refuse", "What material is the prv1 valve body made from?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions ->", out)
