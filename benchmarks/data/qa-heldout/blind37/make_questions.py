"""Generate questions.jsonl for the blind37 held-out set (see README.md). Run: python3 make_questions.py"""
import json
from pathlib import Path


def has(*prods, no=()):
    """A pattern: every product ID named as a whole word, none of `no`."""
    pos = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in prods)
    neg = "".join(rf"(?![\s\S]*\b{p}\b)" for p in no)
    return "^" + neg + pos


def secs(n):
    return rf"\b{n}\s*(s\b|sec)"


def count(n, words):
    return rf"\b{n}\b[\s\S]{{0,40}}({words})"


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6) -- connectors only: prv1 has several start and end steps
q("first_last", "What's the very first thing done when building connector cm19?", all=["Carrier tape break-off"])
q("first_last", "cm13 - which operation closes out the routing?", all=["Withstand voltage test"])
q("first_last", "Could you tell me which operation the cm1 connector starts with?", all=["Install socket part"])
q("first_last", "On cm16, what do the operators do first?", all=["Break off"])
q("first_last", "first op for cm2?", all=["Install contact"])
q("first_last", "I'm balancing the end of the cm14 line: what is its final operation?", all=["Withstand voltage test"])

# product_tools (5)
q("product_tools", "Which tools does the operator need at the prv1 station?",
  all=["O-ring tool", "pressing tool", "general tool", "thread tightening tool"])
q("product_tools", "What tooling do I have to put at the cm13 workstation?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "tools for cm17", all=["go/no-go gauge", "test fixture"])
q("product_tools", "Is there any power tool in the cm1 routing, and which one?", all=["electric screwdriver"])
q("product_tools", "Which press does the cm9 connector call for?", all=["hand press"])

# product_parts (5)
q("product_parts", "Give me the bill of materials for the pressure reducing valve: all part numbers, please.",
  ids=[f"p{n}" for n in range(201, 213)])
q("product_parts", "List the part numbers that go into cm13.", ids=["p2", "p12", "p56", "p84"])
q("product_parts", "cm8: which part numbers end up in the connector itself (leave out the press and the inspection plate)?",
  ids=["p15", "p40", "p41"])
q("product_parts", "On cm12, what parts are assembled, not counting the claw check tooling?", ids=["p26", "p42", "p50"])
q("product_parts", "Which components does op 90 of prv1 use?", ids=["p209", "p210"])

# before_after (8) -- prv1 predecessors as the table states them (op 30 comes after op 120)
q("before_after", "What has to be finished directly before op 50 on prv1?",
  all=["Install diaphragm", "Install spring seat"], none=["Tighten lock nut", "Install stem assembly"])
q("before_after", "Once the stem assembly is installed on the valve, what's the next operation?",
  all=["Tighten lock nut"], none=["Install diaphragm", "Install spring assembly"])
q("before_after", "Which steps can start right after step 5 of prv1 is done?",
  all=["Pre-tighten bonnet", "Apply torque"], none=["Tighten lock nut", "Install diaphragm"])
q("before_after", "Everything that must be complete, directly or indirectly, before we install the spring assembly on prv1?",
  all=["Install diaphragm", "Tighten lock nut", "Install stem assembly", "Insert valve stem", "Install stem O-ring",
       "Press-fit guide bushing", "Install spring seat"], none=["Install seat O-ring", "Press-fit valve seat"])
q("before_after", "prv1: what immediately precedes the valve seat press-fit?",
  all=["Install seat O-ring"], none=["Install stem O-ring", "Press-fit guide bushing"])
q("before_after", "Which operations depend, directly or further down the line, on Insert valve stem in the prv1 routing?",
  all=["Install stem assembly", "Tighten lock nut", "Install diaphragm", "Install spring assembly",
       "Pre-tighten bonnet", "Apply torque"], none=["Press-fit valve seat", "Install seat O-ring"])
q("before_after", "What step comes directly before op 30 of the valve?",
  all=["Tighten lock nut"], none=["Install stem assembly", "Insert valve stem"])
q("before_after", "Before step 11 of prv1 can start, which steps have to be done immediately before it?",
  all=["Insert valve stem", "Press-fit guide bushing"], none=["Install stem O-ring", "Tighten lock nut"])

# times (7) -- prv1 only (the connectors state no times)
q("times", "How long is op 10 on prv1?", pattern=secs(124))
q("times", "Cycle time for step 9 of the pressure reducing valve?", pattern=secs(138))
q("times", "How much time do we allow for installing the stem assembly on prv1?", pattern=secs(147))
q("times", "apply torque - how many seconds?", pattern=secs(78))
q("times", "What's the standard time for tightening the lock nut on prv1?", pattern=secs(58))
q("times", "What is the total assembly time of the pressure reducing valve, summed over all operations?",
  pattern=r"\b1,?135\s*(s\b|sec)")
q("times", "How long should pressing in the guide bushing take?", pattern=secs(102))

# counts (6)
q("counts", "How many operations are in the prv1 routing?", pattern=count(12, "step|operation|op"))
q("counts", "How many different part numbers does prv1 use?", pattern=count(12, "part|component"))
q("counts", "Number of distinct tools on prv1?", pattern=count(4, "tool"))
q("counts", "cm16 has how many steps?", pattern=count(28, "step|operation"))
q("counts", "Can you count the operations in the cm19 process for me?", pattern=count(23, "step|operation"))
q("counts", "How many connector variants are documented?", pattern=count(19, "connector|product|variant"))

# products_using (8)
q("products_using", "Which connectors get screwed together with an electric screwdriver?",
  pattern=has("cm1", "cm13", "cm14", no=("cm2", "cm9", "prv1")))
q("products_using", "Where is the hand press needed?",
  pattern=has("cm9", "cm16", "cm18", "cm19", no=("prv1", "cm13")))
q("products_using", "Which products need a withstand voltage fixture?",
  pattern=has("cm13", "cm14", no=("cm1", "cm16")))
q("products_using", "Which connectors call for the pan head screws p84?",
  pattern=has("cm13", "cm14", no=("cm1", "cm12")))
q("products_using", "Inspection plate p63 - which products is it used on?", pattern=has("cm8", "cm9", no=("cm2", "cm3")))
q("products_using", "Who consumes the positioning springs p25?", pattern=has("cm10", "cm11", no=("cm7", "cm12")))
q("products_using", "Which product is the pressing tool used for?", pattern=has("prv1", no=("cm1", "cm9")))
q("products_using", "On which connectors do we check with inspection plate p60?", pattern=has("cm2", "cm3", no=("cm8", "cm9")))

# loose_step (6)
q("loose_step", "Where does the guide bushing get pressed into the valve body?", all=["Press-fit guide bushing"])
q("loose_step", "Which cm14 step dips the part in oil?", all=["Immerse in electronic oil"])
q("loose_step", "On cm15, at which step are the claws checked with a camera?", all=["CCD inspection"])
q("loose_step", "cm19 - when does the shrink tubing go on?", all=["heat shrink tube"])
q("loose_step", "At which step is the lock nut put on the prv1 valve?", all=["Tighten lock nut"])
q("loose_step", "Where do the guide pins get fitted on cm14?", all=["Install guide pin"])

# part_ref (6)
q("part_ref", "What is p211, and in which product and step is it used?", all=["guide bushing", "prv1"])
q("part_ref", "What's p83 for?", all=["electronic oil", "cm14"])
q("part_ref", "Where does p49 go?", all=["TPA", "cm15"])
q("part_ref", "What is p85?", all=["CCD", "cm15"])
q("part_ref", "p72 - which product and which operation?", all=["guide pin", "cm14"])
q("part_ref", "Which prv1 operations use p203?",
  all=["Press-fit valve seat", "Press-fit guide bushing", "Install stem assembly"])

# refuse (8) -- not stated; no part ID in any of them
q("refuse", "What torque value is the bonnet tightened to on the pressure reducing valve?", refuse=True)
q("refuse", "What colour is the bonnet of prv1?", refuse=True)
q("refuse", "Who supplies the O-rings for the valve?", refuse=True)
q("refuse", "How much does one cm1 connector cost to build?", refuse=True)
q("refuse", "How many operators are needed on the cm16 line per shift?", refuse=True)
q("refuse", "How long does laser marking take on cm7?", refuse=True)
q("refuse", "What is the first operation of connector cm25?", refuse=True)
q("refuse", "What happens in step 15 of prv1?", refuse=True)

out = Path(__file__).with_name("questions.jsonl")
out.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in Q), encoding="utf-8")
if __name__ == "__main__":
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
