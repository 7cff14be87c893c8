"""Write questions.jsonl for the blind30 held-out QA set (the paper's valve and connector documents).

Run from this folder: python3 make_questions.py
Expectations follow the committed documents in docs/ as `kb show` reads them (steps in document
order, no times, no op codes). See README.md.
"""
from __future__ import annotations

import json
from pathlib import Path


def products(ids: list[str], absent: list[str] = ()) -> str:
    """A pattern: every product ID in ids appears as a whole word, none of absent does."""
    need = "".join(rf"(?=.*\b{i}\b)" for i in ids)
    avoid = "".join(rf"(?!.*\b{i}\b)" for i in absent)
    return "(?s)" + need + avoid


def count(n: int, nouns: str, word: str | None = None) -> str:
    """A tolerant count pattern: '12 steps', '12 work steps', 'steps: 12', 'twelve operations'."""
    num = rf"(?:\b{n}\b" + (rf"|\b{word}\b" if word else "") + ")"
    return rf"(?s){num}[^.\n]{{0,30}}\b(?:{nouns})|\b(?:{nouns})\b[^.\n]{{0,20}}{num}"


STEPS = "steps?|operations?|work steps?|tasks?"
PARTS = "parts?|part numbers?|components?|items?"
TOOLS = "tools?|tooling"

Q: list[tuple[str, str, dict]] = []


def q(category: str, question: str, **expect) -> None:
    Q.append((category, question, expect))


# --- first_last -------------------------------------------------------------------------------
q("first_last", "what's the very first thing you do on cn3", all=["Install steel ball"])
q("first_last", "On the cn7 valve, which operation closes out the build?", all=["Install valve sleeve"])
q("first_last", "Last job on relief valve cn10 before it's done?", all=["Install set screw"])
q("first_last", "cm13 - what's the final step, is it the air blow?",
  all=["Withstand voltage test"])
q("first_last", "Where does the cm16 connector build start?", all=["Break off"])
q("first_last", "what do we finish cn9 off with", all=["Install lock nut"])
q("first_last", "For connector cm2, what's step one?", all=["Install contact"])
q("first_last", "I'm new on the cn14 bench. What's the last operation I do?", all=["Install pin"],
  none=["Install valve body"])

# --- product_tools ----------------------------------------------------------------------------
q("product_tools", "what tools do I need at the station for cn1",
  all=["O-ring tool", "O-ring installation tool", "general tool", "thread tightening tool"],
  none=["pressing tool"])
q("product_tools", "Which tooling gets used building check valve cn14?",
  all=["general tool", "pressing tool"], none=["thread tightening", "O-ring"])
q("product_tools", "cn12 tools list please",
  all=["O-ring tool", "general tool", "thread tool"], none=["thread tightening", "pressing tool"])
q("product_tools", "What equipment does the cn5 valve call for?",
  all=["O-ring installation tool", "general tool", "pressing tool"],
  none=["thread tightening", "O-ring tool"])
q("product_tools", "Tools for connector cm13?",
  all=["electric screwdriver", "withstand voltage fixture"])
q("product_tools", "what kit do they use to check cm17",
  all=["go/no-go gauge", "DP series automatic inspection equipment", "test fixture"])
q("product_tools", "If I'm setting up for cn18, which tools should be on the bench?",
  all=["O-ring tool", "general tool", "thread tightening tool"],
  none=["pressing tool", "O-ring installation tool"])

# --- product_parts ----------------------------------------------------------------------------
q("product_parts", "What parts go into cn1?",
  ids=["p109", "p111", "p113", "p115", "p167", "p175"])
q("product_parts", "give me the part numbers for check valve cn3",
  ids=["p103", "p105", "p107", "p11", "p91"])
q("product_parts", "Which components do I pick for a cn18?",
  ids=["p100", "p146", "p148", "p92", "p94", "p95"])
q("product_parts", "bill of parts for cn7", ids=["p101", "p129", "p147", "p152", "p93"])
q("product_parts", "What do I need to pull from stores to build one cn19?",
  ids=["p126", "p163", "p164", "p173", "p174", "p180"])
q("product_parts", "cn4 - which parts does it use?", ids=["p102", "p104", "p106", "p177", "p90"])

# --- before_after (steps follow document order: linear) -----------------------------------------
q("before_after", "On cn1, what comes straight after step 2?", all=["Install spring"],
  none=["Install plug", "Pre-tighten"])
q("before_after", "what's done immediately before the O-ring goes on at the end of cn5",
  all=["Press-fit threaded plug"], none=["Install valve seat", "Install valve core"])
q("before_after", "Everything that has to happen before Install pin on cn14?",
  all=["Install spring", "Install steel ball", "Install valve body"])
q("before_after", "cn3: once the spring is in, which steps are still left?",
  all=["Rotate valve seat", "Apply torque", "Install O-ring"], none=["Install steel ball"])
q("before_after", "Right after the CCD inspection on cm15, what's next?",
  all=["Install plug TPA insulator"], none=["air blow", "positioning claw"])
q("before_after", "What does cm13 do just before the withstand voltage test?",
  all=["High-pressure air blow"], none=["Install fastener", "Snap-fit"])
q("before_after", "Which operations on cn7 must be finished before step 4 can start?",
  all=["Install O-ring", "Install spring", "Install valve core"], none=["Install valve sleeve"])
q("before_after", "cn10, the step that follows Apply torque directly?",
  all=["Install adjusting pin"], none=["Install pin", "Component assembly"])
q("before_after", "after the press-fit on cm8, what steps remain?",
  all=["Template inspection", "High-pressure air blow"],
  none=["Laser marking", "Install socket part"])
q("before_after", "On cn9, which step directly precedes installing the lock nut?",
  all=["Install adjusting screw seat"], none=["Component assembly", "Install valve seat"])

# --- counts -------------------------------------------------------------------------------------
q("counts", "How many steps is the cn10 relief valve?", pattern=count(12, STEPS, "twelve"))
q("counts", "how many operations in the cm16 routing", pattern=count(28, STEPS))
q("counts", "Number of work steps for connector cm19?", pattern=count(23, STEPS))
q("counts", "cn5 is a short one, isn't it - how many steps?", pattern=count(4, STEPS, "four"))
q("counts", "How many different part numbers does cn1 use?", pattern=count(6, PARTS, "six"))
q("counts", "count of distinct parts on cn18?", pattern=count(6, PARTS, "six"))
q("counts", "How many tools does the cn1 build need?", pattern=count(4, TOOLS, "four"))
q("counts", "how many different tools are used on cn14", pattern=count(2, TOOLS, "two"))

# --- products_using -----------------------------------------------------------------------------
q("products_using", "Which valves use the pressing tool?",
  pattern=products(["cn5", "cn6", "cn7", "cn8", "cn10", "cn14", "cn15"], ["cn2", "cn3", "cn4", "cn9"]))
q("products_using", "what builds call for the thread tool", pattern=products(["cn12"], ["cn13", "cn2", "cn9"]))
q("products_using", "Who uses an electric screwdriver?",
  pattern=products(["cm1", "cm13", "cm14"], ["cm2", "cm4", "cm7"]))
q("products_using", "which connectors get pressed on a hand press",
  pattern=products(["cm9", "cm16", "cm18", "cm19"], ["cm2", "cm3", "cm7"]))
q("products_using", "Where is O-ring p175 fitted? Which products?",
  pattern=products(["cn1", "cn9", "cn11", "cn12", "cn13", "cn16"], ["cn2", "cn3", "cn17"]))
q("products_using", "what uses valve body p159", pattern=products(["cn14", "cn15"], ["cn5", "cn13"]))
q("products_using", "Which products consume conical spring p122?",
  pattern=products(["cn5", "cn8"], ["cn6", "cn7"]))
q("products_using", "the pan head screws p84 - which connectors take them?",
  pattern=products(["cm13", "cm14"], ["cm12", "cm15"]))
q("products_using", "Which builds need the foolproof positioning post p68?",
  pattern=products(["cm7", "cm10", "cm11"], ["cm6", "cm12"]))

# --- loose_step ---------------------------------------------------------------------------------
q("loose_step", "On cn9 where does the lock nut get put on?", all=["Install lock nut"],
  pattern=r"\b10\b")
q("loose_step", "which step fits the connecting rod in cn10", all=["Install connecting rod"],
  pattern=r"\b7\b")
q("loose_step", "At what point is the threaded plug pressed home on cn5?",
  all=["Press-fit threaded plug"], pattern=r"\b3\b")
q("loose_step", "cm14 - when does the part get dipped in oil?", all=["Immerse in electronic oil"],
  pattern=r"\b2\b")
q("loose_step", "Which step takes care of the TPA on cm15?", all=["Install plug TPA insulator"],
  pattern=r"\b4\b")
q("loose_step", "where do the heat shrink tubes go on, cm19", all=["heat shrink tube"],
  pattern=r"\b1[34]\b")
q("loose_step", "On cm17, where do they check the threads with the gauge?",
  all=["Thread inspection"], pattern=r"\b2\b")
q("loose_step", "which operation drives the screws home on connector cm1", all=["Install screws"],
  pattern=r"\b8\b")
q("loose_step", "where does the torque get put on in relief valve cn10", all=["Apply torque"],
  pattern=r"\b8\b")

# --- part_ref -----------------------------------------------------------------------------------
q("part_ref", "What's p97, and where does it go?", all=["lock nut", "cn9"])
q("part_ref", "p165 - what is it and which product uses it?", all=["retaining ring", "cn9"])
q("part_ref", "tell me about part p181", all=["steel ball", "cn10"])
q("part_ref", "What is part number p164 used for?", all=["conical valve sleeve", "cn19"])
q("part_ref", "p100?", all=["conical valve core", "cn18"])
q("part_ref", "Which step fits p72, and on what product?", all=["guide pin", "cm14"])
q("part_ref", "what's p157 and how many go in", all=["set screw", "cn10"], pattern=r"\b(2|two)\b")

# --- refuse (not stated in the documents; no part ID in any of them) -----------------------------
q("refuse", "What torque do we tighten cn1 to in the Apply torque step?", refuse=True)
q("refuse", "what colour is the O-ring on the cn1 plug", refuse=True)
q("refuse", "Who supplies the springs for cn13?", refuse=True)
q("refuse", "How much does a cn4 check valve cost to build?", refuse=True)
q("refuse", "What's the first step on relief valve cn27?", refuse=True)
q("refuse", "what tool does step 15 of cn3 use", refuse=True)
q("refuse", "How long does it take to assemble one cn5?", refuse=True)
q("refuse", "cycle time of the snap-fit on cm6?", refuse=True)
q("refuse", "How many operators work the cm12 line?", refuse=True)
q("refuse", "What material is the cn2 valve housing made of?", refuse=True)


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with out.open("w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")
    print(f"{len(Q)} questions -> {out}")


if __name__ == "__main__":
    main()
