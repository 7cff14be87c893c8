"""Write questions.jsonl of the blind631 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products: PTR31 paper tray roller (Markdown), ICL47 ink cartridge latch (xlsx), MFR52 manual feed
roller (prose text, document order), CRL19 cartridge release latch (docx, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
ALL4 = ["PTR31", "ICL47", "MFR52", "CRL19"]


def has(*ids: str) -> str:
    """A pattern naming every product of ids as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def others(*ids: str) -> list[str]:
    return [p for p in ALL4 if p not in ids]


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "What's the very first job on the PTR31 roller?", all=["Load roller shaft"])
q("first_last", "ICL47 — which operation closes out the routing?", all=["Latch function test"])
q("first_last", "Where do we start on a cartridge release latch CRL19?", all=["Clamp latch frame"])
q("first_last", "Last thing done to a CRL19 before it leaves the station?", all=["Release check"])
q("first_last", "Kick-off step for the manual feed roller?", all=["Load feed shaft"])
q("first_last", "MFR52 finishes with which operation?", all=["Runout check"])

# product_tools
q("product_tools", "Give me every tool the paper tray roller PTR31 needs.",
  all=["shaft fixture", "arbor press", "tyre expander", "e-ring applicator", "grease dispenser", "runout gauge"],
  none=["torque driver", "gear pliers"])
q("product_tools", "Tool list for the ink cartridge latch, please.",
  all=["latch nest", "ESD tweezers", "arbor press", "spring hook", "snap fixture", "torque driver", "force gauge"],
  none=["runout gauge"])
q("product_tools", "What do I have to put on the bench to build MFR52?",
  all=["shaft fixture", "arbor press", "e-ring applicator", "gear pliers", "cleaning pad", "runout gauge"],
  none=["tyre expander", "grease dispenser"])
q("product_tools", "Which tools does CRL19 call for across all its steps?",
  all=["latch nest", "ESD tweezers", "arbor press", "spring hook", "torque driver", "force gauge"],
  none=["snap fixture"])
q("product_tools", "Which tool does the ink cartridge latch ICL47 need that the CRL19 release latch doesn't use at all?",
  all=["snap fixture"],
  none=["latch nest", "ESD tweezers", "arbor press", "spring hook", "torque driver", "force gauge"])

# product_parts
q("product_parts", "Full parts list for PTR31?",
  ids=["p15860", "p15861", "p15862", "p15863", "p15864", "p15865", "p15866"])
q("product_parts", "What parts go into one ink cartridge latch?",
  ids=["p15867", "p15868", "p15869", "p15870", "p15871", "p15872", "p15873"])
q("product_parts", "Which part numbers do I need to kit for the manual feed roller MFR52?",
  ids=["p15874", "p15875", "p15865", "p15876"])
q("product_parts", "CRL19 — all the parts, with numbers.",
  ids=["p15877", "p15878", "p15879", "p15870", "p15873"])

# before_after
q("before_after", "On PTR31, which steps feed straight into the e-ring snapping — its direct predecessors only?",
  all=["Fit roller tyre", "Press one-way clutch"], none=["Grease bushings", "Runout check", "Press drive hub"])
q("before_after", "Does the one-way clutch press on PTR31 have to wait for the tyre to be fitted?", yes=False)
q("before_after", "Once the drive hub is pressed on the tray roller, what's the next operation that depends on it?",
  all=["Press one-way clutch"], none=["Fit roller tyre", "Grease bushings"])
q("before_after", "Everything that has to be finished, directly or not, before the ICL47 cover plate gets screwed down?",
  all=["Load latch housing", "Insert latch lever", "Press pivot pin", "Hook latch spring", "Fit release button"],
  none=["Latch function test"])
q("before_after", "Can we fit the release button on ICL47 before the pivot pin is pressed in?", yes=True)
q("before_after", "After the latch hook is pressed on CRL19, which step comes next?",
  all=["Hook latch spring"], none=["Insert release slider", "Fasten frame screws"])
q("before_after", "MFR52: what all has to be done before the drive gear goes on?",
  all=["Load feed shaft", "Press feed rollers", "Secure rollers"], none=["Clean roller surfaces", "Runout check"])

# times
q("times", "How long is step 3 on PTR31?", pattern=r"\b90\b|1\.5 ?min")
q("times", "Total assembly time for one paper tray roller?", pattern=r"\b405\b|6\.75 ?min|6 min(ute)?s? (and )?45")
q("times", "Op 40 on the ink cartridge latch — how many seconds?", pattern=r"\b30\b")
q("times", "Add up all the ICL47 step times for me.", pattern=r"\b215\b")
q("times", "How much time is booked for the runout check on MFR52?", pattern=r"\b75\b|1\.25 ?min|1 min(ute)? (and )?15")
q("times", "What's the total work content of a manual feed roller?", pattern=r"\b255\b|4\.25 ?min|4 min(ute)?s? (and )?15")
q("times", "Greasing the bushings on PTR31 — how long does that take?", pattern=r"\b60\b|\b1 ?min")

# counts
q("counts", "How many operations on the ICL47 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of steps for CRL19?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does PTR31 use?", pattern=r"\b6\b|\bsix\b")
q("counts", "Count the distinct tools on the ink cartridge latch.", pattern=r"\b7\b|\bseven\b")
q("counts", "How many separate part numbers go into a CRL19?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many feed rollers get pressed onto one MFR52 shaft?", pattern=r"\b2\b|\btwo\b")

# products_using
q("products_using", "Which of our products go through the arbor press?", pattern=has(*ALL4))
q("products_using", "Which products need the runout gauge?",
  pattern=has("PTR31", "MFR52"), none=others("PTR31", "MFR52"))
q("products_using", "Which products is part p15865 built into?",
  pattern=has("PTR31", "MFR52"), none=others("PTR31", "MFR52"))
q("products_using", "The latch spring — which products take one?",
  pattern=has("ICL47", "CRL19"), none=others("ICL47", "CRL19"))
q("products_using", "If the torque driver goes down, which products are stuck?",
  pattern=has("ICL47", "CRL19"), none=others("ICL47", "CRL19"))
q("products_using", "Where is p15873 used?",
  pattern=has("ICL47", "CRL19"), none=others("ICL47", "CRL19"))

# loose_step
q("loose_step", "On PTR31, what tool is used when the rubber gets stretched over the core?", all=["tyre expander"])
q("loose_step", "ICL47, the bit where the button clicks into the window — what fixture is that done on?",
  all=["snap fixture"])
q("loose_step", "Which part goes in when they hook the spring on the CRL19?", ids=["p15870"])
q("loose_step", "When they wipe the rollers down on MFR52, what do they wipe with?", all=["cleaning pad"])
q("loose_step", "The greasing job on the tray roller: which part, and how many of them?",
  ids=["p15866"], pattern=r"\b2\b|\btwo\b")
q("loose_step", "How long does it take to drive the pin through the housing and lever on ICL47?", pattern=r"\b35\b")

# part_ref
q("part_ref", "What is p15864?", all=["one-way clutch"])
q("part_ref", "How many p15873 does one ICL47 take?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p15875 — what is it and which product is it for?", all=["feed roller"], pattern=r"\bMFR52\b")
q("part_ref", "In which step is p15879 fitted?", all=["Press latch hook"])
q("part_ref", "What's p15866 and how many go on a PTR31?", all=["shaft bushing"], pattern=r"\b2\b|\btwo\b")

# refuse
q("refuse", "How long does a whole CRL19 take to build?", refuse=True)
q("refuse", "How many seconds is the latch hook press on the cartridge release latch?", refuse=True)
q("refuse", "What torque do the cover plate screws on ICL47 get tightened to?", refuse=True)
q("refuse", "Who supplies the rubber tyre for the paper tray roller?", refuse=True)
q("refuse", "Which grease grade goes on the PTR31 bushings?", refuse=True)
q("refuse", "What's the maximum runout allowed on an MFR52?", refuse=True)
q("refuse", "How many steps does the toner drum unit TDU8 have?", refuse=True)
q("refuse", "What release force does an ICL47 have to hit to pass the function test?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
