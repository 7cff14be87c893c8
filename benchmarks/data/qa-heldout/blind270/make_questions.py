"""Write questions.jsonl for held-out set blind270 (prv1, written blind; facts from `kb show prv1 --json`)."""
import json
from pathlib import Path

PRV = r"\bprv1\b"
TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]
ALL_PARTS = [f"p{n}" for n in range(201, 213)]
TOTAL = r"\b1135\b|\b1,135\b|18 ?min(ute)?s?,? (and )?55|18\.9 ?min"

Q = [
    # first_last: prv1 has four start ops (10, 40, 80, 100) and three end ops (20, 60, 70) by the After column;
    # only document order or the explicit sets are asked.
    ("first_last", "On the prv1 sheet, which operation is written down first?", {"all": ["Install seat O-ring"]}),
    ("first_last", "what's the very last line on the prv1 work instruction, the op at the bottom of the table?", {"all": ["Tighten lock nut"]}),
    ("first_last", "For the pressure reducing valve, which jobs have nothing listed before them, so I can start on any of them straight away?",
     {"all": ["Install seat O-ring", "Install spring seat", "Install stem O-ring", "Press-fit guide bushing"], "none": ["Apply torque", "Install diaphragm"]}),
    ("first_last", "Which prv1 operations is nothing waiting on afterwards - the ones that end a branch?",
     {"all": ["Press-fit valve seat", "Pre-tighten bonnet", "Apply torque"]}),
    ("first_last", "What op number does the prv1 table open with?", {"pattern": r"\b10\b"}),
    ("first_last", "Which operation closes out the prv1 list, going by the order it's written in?", {"all": ["Tighten lock nut"]}),

    # product_tools
    ("product_tools", "What tools do I need laid out at the bench to build a prv1 start to finish?", {"all": TOOLS}),
    ("product_tools", "Which tool do I grab for op 60 on the reducing valve?", {"all": ["thread tightening tool"], "none": ["pressing tool", "O-ring tool"]}),
    ("product_tools", "what tool do we use to get the O-ring into the groove on the valve seat?", {"all": ["O-ring tool"], "none": ["pressing tool"]}),
    ("product_tools", "Tool for op 110 on prv1?", {"all": ["general tool"], "none": ["thread tightening tool", "pressing tool"]}),
    ("product_tools", "When the valve seat goes into the body on prv1, what tool does that take?", {"all": ["pressing tool"], "none": ["O-ring tool"]}),

    # product_parts
    ("product_parts", "Give me every part number that goes into a prv1.", {"ids": ALL_PARTS}),
    ("product_parts", "I'm kitting one pressure reducing valve - what parts do I have to pull from stores?", {"ids": ALL_PARTS}),
    ("product_parts", "Which O-rings does the prv1 take, by part number?", {"ids": ["p201", "p208"]}),
    ("product_parts", "On prv1, which parts are involved in the two press-fit jobs?", {"ids": ["p202", "p203", "p211"]}),

    # before_after (prv1 precedence: 10>20, 120>30, 30>50, 40>50, 50>60, 50>70, 80>90, 90>110, 100>110, 110>120)
    ("before_after", "Before I press the valve seat in on prv1, what has to be done already?",
     {"all": ["Install seat O-ring"], "none": ["Press-fit guide bushing", "Install spring seat"]}),
    ("before_after", "What does the diaphragm step on prv1 have to wait for?",
     {"all": ["Tighten lock nut"], "none": ["Install spring seat", "Press-fit valve seat"]}),
    ("before_after", "what needs finishing before the spring assembly can go on the prv1?",
     {"all": ["Install diaphragm", "Install spring seat"], "none": ["Pre-tighten bonnet", "Apply torque"]}),
    ("before_after", "Which jobs all have to be done, directly or further back, before the stem assembly goes in through the bushing (op 110)?",
     {"all": ["Install stem O-ring", "Insert valve stem", "Press-fit guide bushing"], "none": ["Install seat O-ring", "Install spring seat", "Install diaphragm"]}),
    ("before_after", "Which jobs can only be done once the spring assembly and bonnet are on?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install stem O-ring"]}),
    ("before_after", "Does the stem O-ring have to be fitted at some point before the bonnet gets pre-tightened on prv1?", {"yes": True}),
    ("before_after", "Going by the prv1 sheet, does op 100, pressing in the guide bushing, have to wait for the seat O-ring to be fitted?", {"yes": False}),

    # times (seconds as stored)
    ("times", "How long does it take to put the valve stem into the core on prv1?", {"pattern": r"\b138\b|2 ?min(ute)?s?,? (and )?18"}),
    ("times", "time for the lock nut job?", {"pattern": r"\b58\b"}),
    ("times", "How many seconds is step 7 on the reducing valve?", {"pattern": r"\b78\b"}),
    ("times", "What's the time allowed for op 110 on prv1?", {"pattern": r"\b147\b|2 ?min(ute)?s?,? (and )?27"}),
    ("times", "All in, how long does one prv1 take to assemble if you add up every op?", {"pattern": TOTAL}),
    ("times", "how long should fitting the membrane, the diaphragm, take me?", {"pattern": r"\b71\b"}),
    ("times", "Which single operation on prv1 takes the longest?", {"all": ["Install stem assembly"]}),

    # counts
    ("counts", "How many operations are there in total on the prv1 sheet?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "how many different tools does the pressure reducing valve need?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "How many different part numbers make up a prv1?", {"pattern": r"\b12\b|\btwelve\b"}),
    ("counts", "On prv1, how many steps are done with the general tool?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many of the prv1 jobs need the thread tightening tool?", {"pattern": r"\b3\b|\bthree\b"}),
    ("counts", "How many O-rings go into one reducing valve altogether?", {"pattern": r"\b2\b|\btwo\b"}),

    # products_using (only prv1 in the set)
    ("products_using", "Which product do we use the pressing tool on?", {"pattern": PRV}),
    ("products_using", "what gets built with the O-ring tool?", {"pattern": PRV}),
    ("products_using", "Which product is the lock nut p212 fitted to?", {"pattern": PRV}),
    ("products_using", "Where does the guide bushing get used - which product?", {"pattern": PRV}),
    ("products_using", "Which products call for the thread tightening tool?", {"pattern": PRV}),
    ("products_using", "Part p206, the pressure spring - what product does it go in?", {"pattern": PRV}),

    # loose_step
    ("loose_step", "Which op is the bit where the bushing gets shoved into the body?", {"all": ["Press-fit guide bushing"]}),
    ("loose_step", "On prv1, what's the step called where the rubber membrane gets laid on the stem assembly?", {"all": ["Install diaphragm"]}),
    ("loose_step", "the part where you do the final tightening of the bonnet to spec - which operation is that?", {"all": ["Apply torque"], "none": ["Pre-tighten bonnet"]}),
    ("loose_step", "Which step has me snugging the bonnet down onto the body first, before it's torqued?", {"all": ["Pre-tighten bonnet"]}),
    ("loose_step", "What's the op where the stem gets pushed into the valve core called?", {"all": ["Insert valve stem"]}),
    ("loose_step", "Which operation is sitting the spring seat on top of the pressure spring?", {"all": ["Install spring seat"]}),

    # part_ref
    ("part_ref", "what is p204?", {"all": ["diaphragm"]}),
    ("part_ref", "Which step is p211 used in?", {"all": ["Press-fit guide bushing"]}),
    ("part_ref", "How many of p212 go on a prv1?", {"pattern": r"\b(1|one|a single)\b"}),
    ("part_ref", "p209 - where does that get used on the valve?", {"all": ["Install stem O-ring", "Insert valve stem"]}),
    ("part_ref", "What's p210 and which op fits it?", {"all": ["valve core", "Insert valve stem"]}),

    # refuse (no part ID in the question)
    ("refuse", "What torque value do I set for tightening the bonnet on prv1?", {"refuse": True}),
    ("refuse", "Who supplies the diaphragm for the reducing valve?", {"refuse": True}),
    ("refuse", "What grease should I put on the O-rings before fitting them?", {"refuse": True}),
    ("refuse", "How long does the leak test on prv1 take?", {"refuse": True}),
    ("refuse", "What does the valve body cost per piece?", {"refuse": True}),
    ("refuse", "What outlet pressure is the prv1 spring set to?", {"refuse": True}),
    ("refuse", "How long does it take to assemble the check valve cv3?", {"refuse": True}),
    ("refuse", "Which station and how many operators are on the prv1 line?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
