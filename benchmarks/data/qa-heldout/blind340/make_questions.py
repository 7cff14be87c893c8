"""Write questions.jsonl of the blind340 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in
seconds as stored). Products: ZF4 (zipper foot), WF8 (walking foot), NC3 (needle clamp), TNC6
(twin needle clamp, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


def n(num: int, word: str) -> str:
    return rf"\b{num}\b|\b{word}\b"


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what's the very first thing you do when building the ZF4 zipper foot?", all=["Clamp foot sole"])
q("first_last", "On the walking foot, which job is the last one before it's done?", all=["Walking check"])
q("first_last", "how do I get started on NC3", all=["Hold clamp body"])
q("first_last", "Last thing that happens to the twin needle clamp?", all=["Needle spacing check"])
q("first_last", "ZF4 - which operation finishes it off?", all=["Slide test"])
q("first_last", "where does the WF8 build begin", all=["Load foot body"])

# product_tools (5)
q("product_tools", "What tools do I need to collect for the whole ZF4 job?",
  all=["sole fixture", "arbor press", "flat-nose pliers", "rivet press", "spring hook", "torque driver", "slide gauge"])
q("product_tools", "tools list for NC3 please",
  all=["bench vise", "arbor press", "spring hook", "flat screwdriver", "glue dispenser", "needle gauge"])
q("product_tools", "Can you tell me every tool I'd be using while putting the twin needle clamp together?",
  all=["holding fixture", "bush press", "assembly tweezers", "flat screwdriver", "guide pliers", "needle gauge"])
q("product_tools", "which tools does the walking foot WF8 need altogether?",
  all=["foot nest", "pin press", "assembly tweezers", "spring hook", "torque driver", "snap fixture",
       "oil dispenser", "stroke tester"])
q("product_tools", "I've already got a spring hook and a torque driver on my bench. What other tools do I need to build a WF8?",
  all=["foot nest", "pin press", "assembly tweezers", "snap fixture", "oil dispenser", "stroke tester"])

# product_parts (4)
q("product_parts", "what parts go into a ZF4?",
  ids=["p11021", "p11022", "p11023", "p11024", "p11025", "p11026", "p11027", "p11028"])
q("product_parts", "Give me the parts list for the walking foot.",
  ids=["p11021", "p11029", "p11030", "p11031", "p11032", "p11033", "p11034"])
q("product_parts", "Which parts do I have to pull from stores to make one NC3?",
  ids=["p11020", "p11035", "p11036", "p11037"])
q("product_parts", "what bits and pieces make up the TNC6 twin clamp",
  ids=["p11020", "p11036", "p11037", "p11038", "p11039"])

# before_after (7)
q("before_after", "Before I can put the knob on the ZF4, what has to be finished first?",
  all=["Fit slide bar", "Hook clamp spring"], none=["Slide test"])
q("before_after", "on the zipper foot, once the bracket is riveted on, what do I do straight after?",
  all=["Hook clamp spring"], none=["Press guide pin", "Fit slide bar"])
q("before_after", "Am I allowed to fit the slide bar on ZF4 before the shank bracket has been riveted?", yes=True)
q("before_after", "What needs doing on WF8 before the bottom sole can be snapped on?",
  all=["Hook return spring", "Screw operating fork"], none=["Oil pivot", "Walking check"])
q("before_after", "once the pivot pin is pressed in on the walking foot, what's next?",
  all=["Mount upper feed plate"], none=["Screw operating fork"])
q("before_after", "NC3: what do you do after the thumb screw has been screwed in?",
  all=["Lock thumb screw"], none=["Hold clamp body", "Press guide bush"])
q("before_after", "on the twin needle clamp, do the bushes have to be pressed in before the thread guides get clipped on?",
  yes=True)

# times (7)
q("times", "how long does step 4 on ZF4 take?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "How much time is allowed for the slide test on the zipper foot?", pattern=r"\b120\b|\b2 ?min")
q("times", "What's the total time to build one ZF4?", pattern=r"\b385\b|\b6 ?min\w* (and )?25\b")
q("times", "op 50 on the walking foot, how long is that?", pattern=r"\b35\b")
q("times", "how long does a whole WF8 take start to finish", pattern=r"\b220\b|\b3 ?min\w* (and )?40\b")
q("times", "On NC3, how long is the check where you push the test needle in?", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Adding up all the steps, how long does one needle clamp NC3 take?", pattern=r"\b210\b|\b3\.5 ?min")

# counts (6)
q("counts", "how many steps are there in ZF4?", pattern=n(7, "seven"))
q("counts", "How many operations does the walking foot go through?", pattern=n(8, "eight"))
q("counts", "how many different tools do I need for NC3?", pattern=n(6, "six"))
q("counts", "How many screws go into one WF8?", pattern=n(2, "two"))
q("counts", "How many different part numbers are used on the TNC6?", pattern=n(5, "five"))
q("counts", "If I count every single piece, how many parts go into one zipper foot?", pattern=n(10, "ten"))

# products_using (6)
q("products_using", "which of our products use the spring hook?", pattern=prods("ZF4", "WF8", "NC3"), none=["TNC6"])
q("products_using", "What do we build that needs the torque driver?", pattern=prods("ZF4", "WF8"), none=["NC3", "TNC6"])
q("products_using", "where is part p11021 used?", pattern=prods("ZF4", "WF8"), none=["NC3", "TNC6"])
q("products_using", "Which products have a thumb screw in them?", pattern=prods("NC3", "TNC6"), none=["ZF4", "WF8"])
q("products_using", "what jobs is the needle gauge used on", pattern=prods("NC3", "TNC6"), none=["ZF4", "WF8"])
q("products_using", "Which products go through the arbor press?", pattern=prods("ZF4", "NC3"), none=["WF8", "TNC6"])

# loose_step (6)
q("loose_step", "On the zipper foot, what's the step called where you put the little dial on top?",
  all=["Screw adjusting knob"])
q("loose_step", "what do I use to put the oil on the walking foot?", all=["oil dispenser"])
q("loose_step", "the bit where the fork thing gets bolted to the side of the walking foot - which parts go in there?",
  ids=["p11033", "p11021"])
q("loose_step", "which step on NC3 is the one with the drop of glue on the screw?", all=["Lock thumb screw"])
q("loose_step", "In TNC6, which step is it where the little bushings get pushed into the holes, and what tool does it?",
  all=["Press needle bushes", "bush press"])
q("loose_step", "which step fixes the bracket onto the back of the zipper foot sole?", all=["Rivet shank bracket"])

# part_ref (5)
q("part_ref", "what is p11027 for?", all=["clamp spring"])
q("part_ref", "how many of p11037 go into one TNC6?", pattern=n(2, "two"))
q("part_ref", "p11030 - what is it and which product does it go in?", all=["pivot pin", "WF8"])
q("part_ref", "Which step uses p11025?", all=["Rivet shank bracket"])
q("part_ref", "what's p11036, and which products is it in?", all=["needle guide bush"], pattern=prods("NC3", "TNC6"))

# refuse (8): the documents cannot answer these; no part ID in them
q("refuse", "What torque should the torque driver be set to for the knob screws on the zipper foot?", refuse=True)
q("refuse", "who supplies the return spring for the walking foot?", refuse=True)
q("refuse", "How long does it take to build one TNC6?", refuse=True)
q("refuse", "what material is the zipper foot sole made from", refuse=True)
q("refuse", "How much does one NC3 cost to make?", refuse=True)
q("refuse", "how many steps does the buttonhole foot BH2 have?", refuse=True)
q("refuse", "Which brand of thread locker goes on the NC3 thumb screw?", refuse=True)
q("refuse", "what air pressure does the pin press run at on WF8?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
