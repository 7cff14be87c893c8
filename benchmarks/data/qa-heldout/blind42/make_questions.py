"""Generate questions.jsonl for the blind42 held-out set (written blind; see README.md)."""
import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


def w(name):
    return r"\b" + name + r"\b"


# first_last (valves: document order)
q("first_last", "On check valve cn3, what's the very first thing the operator does?", all=["Install steel ball"])
q("first_last", "Which operation closes out the cn9 relief valve?", all=["Install lock nut"])
q("first_last", "What does the cn14 build end with?", all=["Install pin"])
q("first_last", "Last job on cn18 before it leaves the station?", all=["Apply torque"])
q("first_last", "How do we start a cn5?", all=["Install valve core"])
q("first_last", "Tell me the opening operation of relief valve cn10.", all=["Install O-ring"])

# product_tools
q("product_tools", "Which tools does an operator need at the bench for cn14?", all=["general tool", "pressing tool"], none=["O-ring", "thread"])
q("product_tools", "What tooling goes into building cn3?", all=["general tool", "thread tightening tool", "O-ring installation tool"], none=["pressing tool"])
q("product_tools", "List the tools used on the pressure reducing valve prv1.", all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "What do I have to lay out tool-wise for cn12?", all=["O-ring tool", "general tool", "thread tool"], none=["pressing tool"])
q("product_tools", "Which hand tools and fixtures does cn18 call for?", all=["O-ring tool", "general tool", "thread tightening tool"], none=["pressing tool"])

# product_parts
q("product_parts", "What parts go into cn3?", ids=["p105", "p103", "p91", "p107", "p11"])
q("product_parts", "Give me the bill of materials for cn14.", ids=["p161", "p158", "p159", "p160"])
q("product_parts", "Which part numbers does prv1 consume?", ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "Which parts do I pick for one cn5?", ids=["p118", "p122", "p116", "p120", "p178"])

# before_after (prv1: explicit precedence)
q("before_after", "On prv1, what has to happen right before op 20?", all=["Install seat O-ring"], none=["Install diaphragm", "Press-fit guide bushing"])
q("before_after", "Once the stem O-ring is on (prv1), what's the next operation?", all=["Insert valve stem"], none=["Tighten lock nut"])
q("before_after", "Which operations feed directly into Install spring assembly on prv1?", all=["Install diaphragm", "Install spring seat"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "What follows op 50 on prv1?", all=["Pre-tighten bonnet", "Apply torque"], none=["Install seat O-ring"])
q("before_after", "Everything that must be finished before the diaphragm can go in on prv1 - what is it?", all=["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring", "Press-fit guide bushing"], none=["Install spring seat", "Press-fit valve seat", "Install seat O-ring"])
q("before_after", "Which prv1 operations can only be done some time after Press-fit guide bushing?", all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"], none=["Install seat O-ring", "Insert valve stem", "Press-fit valve seat"])
q("before_after", "What must be done immediately before the lock nut is tightened on prv1?", all=["Install stem assembly"], none=["Install diaphragm", "Install seat O-ring"])

# times (only prv1 states times)
q("times", "How long is op 110 on prv1, in seconds?", pattern=w("147"))
q("times", "What time is allowed for Install diaphragm on prv1?", pattern=w("71"))
q("times", "How many seconds does tightening the lock nut take on prv1?", pattern=w("58"))
q("times", "Time for prv1 step 2?", pattern=w("82"))
q("times", "What's the total assembly time for one prv1?", pattern=w("1135"))
q("times", "On prv1, how long does the bonnet pre-tightening take?", pattern=w("67"))

# counts
q("counts", "How many operations are in the prv1 routing?", pattern=r"\b(12|twelve)\b.*(steps|operations|ops)")
q("counts", "How many steps does relief valve cn10 have?", pattern=r"\b(12|twelve)\b")
q("counts", "Number of steps to build cn14?", pattern=r"\b(4|four)\b")
q("counts", "How many different part numbers does prv1 use?", pattern=r"\b(12|twelve)\b.*(parts|part numbers|components)")
q("counts", "How many distinct tools are needed for prv1?", pattern=r"\b(4|four)\b.*tools?")
q("counts", "How many parts go into cn3?", pattern=r"\b(5|five)\b.*(parts|part numbers|components)")

# products_using
q("products_using", "Which products need the pressing tool?", pattern=r"(?=.*\bcn5\b)(?=.*\bcn6\b)(?=.*\bcn7\b)(?=.*\bcn8\b)(?=.*\bcn10\b)(?=.*\bcn14\b)(?=.*\bcn15\b)(?=.*\bprv1\b)", none=["cn2", "cn3", "cn4", "cn9", "cn18", "cn19"])
q("products_using", "Where is the thread tool used?", pattern=w("cn12"), none=["cn13", "prv1", "cn9"])
q("products_using", "Which valves consume O-ring p178?", all=["cn5", "cn8"], none=["cn6", "cn7", "cn9", "prv1"])
q("products_using", "Which products use part p161?", all=["cn14", "cn15"], none=["cn16", "cn13", "prv1"])
q("products_using", "O-ring p172 - which valves fit it?", pattern=r"(?=.*\bcn2\b)(?=.*\bcn16\b)(?=.*\bcn17\b)", none=["cn3", "cn5", "prv1"])
q("products_using", "Which assemblies take plug p111?", pattern=r"(?=.*\bcn1\b)(?=.*\bcn11\b)(?=.*\bcn12\b)(?=.*\bcn13\b)(?=.*\bcn16\b)", none=["cn2", "cn17", "prv1"])
q("products_using", "Which products get O-ring p173 installed?", pattern=r"(?=.*\bcn9\b)(?=.*\bcn19\b)", none=["cn5", "cn8", "prv1"])

# loose_step
q("loose_step", "On prv1, where does the lock nut get put on?", all=["Tighten lock nut"])
q("loose_step", "Which cn14 step puts the pin in?", all=["Install pin"])
q("loose_step", "Which operation on prv1 takes care of the guide bushing?", all=["Press-fit guide bushing"])
q("loose_step", "At which step of cn10 does the connecting rod go in?", all=["Install connecting rod"])
q("loose_step", "Where does the retaining ring get fitted on cn9?", all=["Install retaining ring"])
q("loose_step", "When is the diaphragm laid onto the stem assembly on prv1?", all=["Install diaphragm"])

# part_ref
q("part_ref", "What is part p209?", all=["valve stem"])
q("part_ref", "What kind of part is p165?", all=["retaining ring"])
q("part_ref", "p144 - what is that?", all=["connecting rod"])
q("part_ref", "What's p164?", all=["conical valve sleeve"])
q("part_ref", "Which part is p212?", all=["lock nut"])

# refuse (not stated in the documents)
q("refuse", "What torque value is the bonnet tightened to on prv1?", refuse=True)
q("refuse", "What colour is the bonnet on the pressure reducing valve?", refuse=True)
q("refuse", "Who supplies the O-rings for cn2?", refuse=True)
q("refuse", "How much does a cn9 relief valve cost to make?", refuse=True)
q("refuse", "What are the steps for check valve cn27?", refuse=True)
q("refuse", "What is step 15 of cn3?", refuse=True)
q("refuse", "Which grease do we put on the O-rings of cn13?", refuse=True)
q("refuse", "How long does it take to assemble a cn6?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(x) + "\n" for x in Q))
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), dict(Counter(x["category"] for x in Q)))
