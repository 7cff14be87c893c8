"""Write questions.jsonl of the blind662 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = [
    # first_last
    ("first_last", "hbd4 battery door, what we do first?", {"all": ["Place door frame"]}),
    ("first_last", "Last operation of HBD4 is which one?", {"all": ["Check opening force"]}),
    ("first_last", "where the RTC8 clip begin, first step please", {"all": ["Load clip body"]}),
    ("first_last", "RTC8 end with what step?", {"all": ["Pull test"]}),
    ("first_last", "For rtc3 which operation is at start?", {"all": ["Place clip frame"]}),
    ("first_last", "what is final job on the RTC3 clip", {"all": ["Visual check"]}),
    # product_tools
    ("product_tools", "Which tools I need for build HBD4?",
     {"all": ["door nest", "pin press", "micro tweezers", "contact pliers", "glue dispenser", "snap fixture", "force gauge"]}),
    ("product_tools", "tell me all tool for the receiver tube clip RTC8",
     {"all": ["clip nest", "micro tweezers", "pin press", "spring loader", "glue dispenser", "snap fixture",
              "laser marker", "force gauge"]}),
    ("product_tools", "RTC3 station, what tools must be ready there?",
     {"all": ["assembly fixture", "micro tweezers", "guide pliers", "torque driver", "label applicator", "magnifier lamp"]}),
    ("product_tools", "on rtc3 step 4 which tool is use?", {"all": ["torque driver"], "none": ["guide pliers", "label applicator"]}),
    ("product_tools", "What tool for press the hinge pin in HBD4?", {"all": ["pin press"], "none": ["snap fixture"]}),
    # product_parts
    ("product_parts", "list of parts for HBD4 door please",
     {"ids": ["p16380", "p16381", "p16382", "p16383", "p16384", "p16385", "p16386"]}),
    ("product_parts", "what parts goes into RTC8?",
     {"ids": ["p16387", "p16388", "p16389", "p16390", "p16385", "p16391"]}),
    ("product_parts", "Give me the part numbers of rtc3",
     {"ids": ["p16392", "p16388", "p16393", "p16394", "p16395", "p16396"]}),
    ("product_parts", "hbd4 step 5, which parts i need?", {"ids": ["p16384", "p16385"]}),
    # before_after
    ("before_after", "Before snap the door lid on HBD4, which steps must be finish directly?",
     {"all": ["Fit detent spring", "Glue seal gasket"], "none": ["Check opening force"]}),
    ("before_after", "HBD4: battery contact is inserted, what come next?",
     {"all": ["Glue seal gasket"], "none": ["Check opening force"]}),
    ("before_after", "is the gasket gluing needed before we check opening force on hbd4?", {"yes": True}),
    ("before_after", "on HBD4 must hinge pin be pressed before the battery contact goes in?", {"yes": False}),
    ("before_after", "RTC8 close latch, what has to be done just before it?",
     {"all": ["Press retaining pin", "Dose adhesive"], "none": ["Laser mark", "Pull test"]}),
    ("before_after", "after step 1 of rtc8 which steps can start?",
     {"all": ["Insert tube grip", "Fit leaf springs"], "none": ["Laser mark", "Pull test"]}),
    ("before_after", "rtc3 - after mounting the wire guide what is next step?",
     {"all": ["Screw cover plate"], "none": ["Insert tube grip", "Place clip frame"]}),
    # times
    ("times", "How long take step 5 on HBD4?", {"pattern": r"\b90\b|1[.,]5\s*min"}),
    ("times", "total time for one HBD4 door?", {"pattern": r"\b390\b|6[.,]5\s*min"}),
    ("times", "hbd4 how many seconds for snapping the lid", {"pattern": r"\b25\b"}),
    ("times", "the opening force check on HBD4, how much time it is?", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "RTC8 whole clip, how long all steps together?", {"pattern": r"\b280\b"}),
    ("times", "time of step 7 at rtc8?", {"pattern": r"\b50\b"}),
    ("times", "RTC8 putting the leaf springs, seconds?", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "how many steps has HBD4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Number of operations in RTC8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "rtc3 have how many steps?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools RTC8 use?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "count of tools for rtc3 please", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many leaf spring go in one RTC8?", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "Which products use the micro tweezers?", {"all": ["HBD4", "RTC8", "RTC3"]}),
    ("products_using", "pin press is needed for what products?", {"all": ["HBD4", "RTC8"], "none": ["RTC3"]}),
    ("products_using", "where do we use force gauge, which product", {"all": ["HBD4", "RTC8"], "none": ["RTC3"]}),
    ("products_using", "which products need the adhesive dots?", {"all": ["HBD4", "RTC8"], "none": ["RTC3"]}),
    ("products_using", "the tube grip part, in which products it go?", {"all": ["RTC8", "RTC3"], "none": ["HBD4"]}),
    ("products_using", "what product is using torque driver?", {"all": ["RTC3"], "none": ["HBD4", "RTC8"]}),
    # loose_step
    ("loose_step", "HBD4, the part where they put rubber ring on the door rim - which tool?",
     {"all": ["glue dispenser"]}),
    ("loose_step", "on hbd4 where door is opened and closed five times, what tool for that?",
     {"all": ["force gauge"]}),
    ("loose_step", "rtc8 the step when springs go under the latch, how long it takes?", {"pattern": r"\b45\b"}),
    ("loose_step", "rtc8 when pressing the pin across jaw, what step is before?",
     {"all": ["Insert tube grip"], "none": ["Pull test"]}),
    ("loose_step", "for RTC3 the sticker step, which part number?", {"ids": ["p16396"]}),
    ("loose_step", "rtc3 where screws are driven in, what parts there?", {"ids": ["p16394", "p16395"]}),
    # part_ref
    ("part_ref", "what is p16382?", {"all": ["detent spring"]}),
    ("part_ref", "how many of p16390 for one clip", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p16391 is used in which step?", {"all": ["Close latch"]}),
    ("part_ref", "What part is p16395", {"all": ["screw"]}),
    ("part_ref", "p16383 belong to which product?", {"pattern": r"\bHBD4\b"}),
    # refuse
    ("refuse", "total time for RTC3 clip?", {"refuse": True}),
    ("refuse", "how long is screwing the cover plate on rtc3", {"refuse": True}),
    ("refuse", "What torque for the screws on RTC3?", {"refuse": True}),
    ("refuse", "which glue brand we use for the HBD4 gasket?", {"refuse": True}),
    ("refuse", "how much cost one HBD4 door?", {"refuse": True}),
    ("refuse", "opening force limit for HBD4 in newton?", {"refuse": True}),
    ("refuse", "how many operators work on the RTC8 line?", {"refuse": True}),
    ("refuse", "first step of HBD5 please", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
