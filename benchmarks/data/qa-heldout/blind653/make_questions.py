"""Write questions.jsonl for the held-out set blind653 (written blind, from docs/prv1.md and `kb show prv1`)."""
import json
from pathlib import Path

P = r"\bprv1\b"
ALL_IDS = [f"p{n}" for n in range(201, 213)]
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]

Q = [
    # first_last: document order (op 10 first, op 120 last); precedence sources 10/40/80/100, sinks 20/60/70
    ("first_last", "whats the first job on prv1?", {"all": ["Install seat O-ring"]}),
    ("first_last", "How does the prv1 work instruction start?", {"all": ["Install seat O-ring"]}),
    ("first_last", "which op is written down last on the prv1 sheet?", {"all": ["Tighten lock nut"]}),
    ("first_last", "Last row in the pressure reducing valve table - what step is that?", {"all": ["Tighten lock nut"]}),
    ("first_last", "On prv1, which steps can I start straight away without waiting for anything?",
     {"all": ["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"],
      "none": ["Insert valve stem", "Install stem assembly", "Install spring assembly", "Install diaphragm"]}),
    ("first_last", "which prv1 steps have nothing coming after them?",
     {"all": ["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut"]}),
    # product_tools
    ("product_tools", "what tools do i need for prv1?", {"all": TOOLS}),
    ("product_tools", "Which tools should I grab for building the pressure reducing valve?", {"all": TOOLS}),
    ("product_tools", "list every tool on the prv1 instruction", {"all": TOOLS}),
    ("product_tools", "tools for the pressure reducer prv1, all of them please", {"all": TOOLS}),
    ("product_tools", "Apart from the general tool, what other tools does prv1 use?",
     {"all": ["O-ring tool", "pressing tool", "thread tightening tool"]}),
    # product_parts
    ("product_parts", "What parts go into prv1?", {"ids": ALL_IDS}),
    ("product_parts", "can you give me the full parts list for the pressure reducing valve", {"ids": ALL_IDS}),
    ("product_parts", "all the part numbers I need to build one prv1?", {"ids": ALL_IDS}),
    ("product_parts", "Which O-rings does the prv1 take?", {"ids": ["p201", "p208"]}),
    # before_after (precedence as stored: 10>20; 80>90>110>120>30>50>60,70; 100>110; 40>50)
    ("before_after", "what does the diaphragm step have to wait for directly?",
     {"all": ["Tighten lock nut"], "none": ["Press-fit valve seat", "Install spring assembly"]}),
    ("before_after", "Everything that has to be done before the spring assembly goes in on prv1?",
     {"all": ["Install diaphragm", "Install spring seat", "Tighten lock nut", "Install stem assembly",
              "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Install seat O-ring", "Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "whats the very next step after putting the o-ring on the stem?", {"all": ["Insert valve stem"]}),
    ("before_after", "Which steps come directly after op 50 on prv1?", {"all": ["Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "do I have to press the guide bushing in before tightening the lock nut?", {"yes": True}),
    ("before_after", "On prv1, does the diaphragm go on before the lock nut gets tightened?", {"yes": False}),
    ("before_after", "what must be done right before the lock nut is tightened?",
     {"all": ["Install stem assembly"], "none": ["Install diaphragm"]}),
    # times (seconds as stored; total 1135 s)
    ("times", "how long does the seat o-ring take?", {"pattern": r"\b124\b"}),
    ("times", "Time for op 90 on prv1?", {"pattern": r"\b138\b"}),
    ("times", "How many seconds is step 3 of the pressure reducing valve?", {"pattern": r"\b71\b"}),
    ("times", "how long to torque the bonnet?", {"pattern": r"\b78\b"}),
    ("times", "How long does it take to put the lock nut on?", {"pattern": r"\b58\b"}),
    ("times", "total assembly time for one prv1?",
     {"pattern": r"\b1[,.]?135\b|\b18\s*min\w*\s*(and\s*)?55\b|\b18\.9\d*\s*min"}),
    ("times", "Which step on prv1 takes the longest, and how long?",
     {"all": ["Install stem assembly"], "pattern": r"\b147\b"}),
    # counts
    ("counts", "how many steps are there for prv1?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "How many different tools does the pressure reducing valve need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "how many different parts are in prv1", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "In how many steps do I use the general tool?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many O-rings in total go into one prv1?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how many prv1 steps need the thread tightening tool?", {"pattern": r"\b3\b|\bthree\b"}),
    # products_using (one product in the set)
    ("products_using", "which products use the pressing tool?", {"pattern": P}),
    ("products_using", "What do we build with the O-ring tool?", {"pattern": P}),
    ("products_using", "Which product has a lock nut in it?", {"pattern": P}),
    ("products_using", "what products need the thread tightening tool", {"pattern": P}),
    ("products_using", "Which products take a guide bushing?", {"pattern": P}),
    ("products_using", "what product is the diaphragm for?", {"pattern": P}),
    # loose_step
    ("loose_step", "what tool do I use when shoving the bushing into the body?",
     {"all": ["pressing tool"], "none": ["general tool", "O-ring tool"]}),
    ("loose_step", "how long does screwing the nut down on the stem take?", {"pattern": r"\b58\b"}),
    ("loose_step", "Which step is the one where the stem gets pushed into the core?", {"all": ["Insert valve stem"]}),
    ("loose_step", "When I put the little ring on the stem, what's the ring's part number?",
     {"pattern": r"\bp208\b", "none": ["p201"]}),
    ("loose_step", "the step where the bonnet gets snugged up first, before the real torque - what tool is that?",
     {"all": ["thread tightening tool"]}),
    ("loose_step", "how many seconds for pushing the seat into the valve body?", {"pattern": r"\b82\b"}),
    ("loose_step", "What part goes on when the spring stuff gets covered up?", {"ids": ["p207"]}),
    # part_ref
    ("part_ref", "what is p211?", {"all": ["guide bushing"]}),
    ("part_ref", "p206 - what's that part?", {"all": ["pressure spring"]}),
    ("part_ref", "What's p204 used for?", {"all": ["diaphragm"]}),
    ("part_ref", "Which steps use p209?", {"all": ["Install stem O-ring", "Insert valve stem"]}),
    ("part_ref", "which ops touch p203?",
     {"all": ["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"]}),
    ("part_ref", "how many of p212 do I need for one valve?", {"pattern": r"\b1\b|\bone\b"}),
    # refuse (no part ID in a refusal question)
    ("refuse", "What torque value does the bonnet get tightened to?", {"refuse": True}),
    ("refuse", "what does the pressing tool cost?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for prv1?", {"refuse": True}),
    ("refuse", "what material is the diaphragm made of", {"refuse": True}),
    ("refuse", "What outlet pressure is the prv1 set to?", {"refuse": True}),
    ("refuse", "How long does it take to assemble the check valve cv2?", {"refuse": True}),
    ("refuse", "which grease goes on the o-rings?", {"refuse": True}),
    ("refuse", "How many prv1 do we build per shift?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with open(out, "w", encoding="utf-8") as fh:
    for cat, q, e in Q:
        fh.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
print(len(Q), "questions ->", out)
