"""Write questions.jsonl of the blind248 held-out set (run from this folder)."""
import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "What's the very first job on the GDB7 opener?", all=["Mount drive motor"])
q("first_last", "Which operation closes out gdb7?", all=["Cycle test"])
q("first_last", "Where do you start when building an OTR4 rail?", all=["Clamp rail sections"])
q("first_last", "Last thing done on OTR4 before it leaves the station?", all=["Check rail straightness"])
q("first_last", "On the chain rail GCH3, what step comes first?", all=["Clamp chain rail"])
q("first_last", "What do operators finish GCH3 with?", all=["Apply warning label"])
# product_tools
q("product_tools", "Which tools does someone need to build a GDB7?",
  all=["torque driver", "arbor press", "belt tension gauge", "ESD tweezers", "limit programmer", "lens fixture", "force gauge"])
q("product_tools", "List the tools used across the whole OTR4 assembly.",
  all=["rail fixture", "rubber mallet", "torque driver", "feeler gauge"])
q("product_tools", "what tooling should be at the bench for GCH3?",
  all=["rail fixture", "torque driver", "trolley guide", "chain hook", "belt tension gauge", "label roller"])
q("product_tools", "Is a rubber mallet used anywhere on GDB7?", yes=False)
q("product_tools", "Do I need a feeler gauge for the OTR4 rail?", yes=True)
# product_parts
q("product_parts", "Give me every part number that goes into GDB7.",
  ids=["p2580", "p2581", "p2582", "p2583", "p2584", "p2585", "p2586"])
q("product_parts", "What parts make up the OTR4 T-rail?", ids=["p2587", "p2588", "p2589", "p2591", "p2590", "p2584"])
q("product_parts", "Which components are consumed building one GCH3?",
  ids=["p2592", "p2593", "p2584", "p2589", "p2594", "p2595", "p2596"])
q("product_parts", "What is the base part of the OTR4?", ids=["p2587"])
# before_after
q("before_after", "On GDB7, what has to be finished before the travel limits get programmed?",
  all=["Route drive belt", "Install logic board"], none=["Snap light lens", "Cycle test"])
q("before_after", "Which step comes straight after pressing the sprocket on GDB7?",
  all=["Route drive belt"], none=["Install logic board", "Cycle test"])
q("before_after", "For the GDB7, everything that must be done before the light lens is snapped in?",
  all=["Mount drive motor", "Press drive sprocket", "Route drive belt", "Install logic board", "Program travel limits"],
  none=["Cycle test"])
q("before_after", "OTR4: what needs to be done before you can bolt on the header bracket?",
  all=["Fit rail joiner", "Fit end stops"], none=["Check rail straightness"])
q("before_after", "Once the carriage trolley is in the OTR4 rail, what's the next step?",
  all=["Fit end stops"], none=["Bolt header bracket", "Check rail straightness"])
q("before_after", "On OTR4, which steps follow directly once the rail sections are clamped?",
  all=["Fit rail joiner", "Insert carriage trolley"], none=["Bolt header bracket", "Check rail straightness"])
q("before_after", "On GCH3, what do you do right after the roller chain is threaded?",
  all=["Set chain tension"], none=["Apply warning label", "Insert trolley"])
# times
q("times", "How long does step 3 of GDB7 take?", pattern=r"\b120\b|\b2 min")
q("times", "How much time is allowed for the cycle test on the GDB7?", pattern=r"\b180\b|\b3 min")
q("times", "What's the total assembly time for one GDB7 opener?", pattern=r"\b560\b")
q("times", "How long to put the logic board into GDB7?", pattern=r"\b50\b")
q("times", "On OTR4, how many seconds for bolting the header bracket?", pattern=r"\b90\b")
q("times", "Time for OTR4 step 4?", pattern=r"\b20\b")
q("times", "Add up all the step times for OTR4 - what's the total?", pattern=r"\b330\b")
# counts
q("counts", "How many steps are in the GDB7 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does the OTR4 rail have?", pattern=r"\b6\b|\bsix\b")
q("counts", "Number of distinct tools on GCH3?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different parts does GDB7 need?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many different tools are used on OTR4?", pattern=r"\b4\b|\bfour\b")
q("counts", "count the steps on the chain drive rail GCH3", pattern=r"\b6\b|\bsix\b")
# products_using
q("products_using", "Which products use the torque driver?", pattern=r"(?s)(?=.*\bGDB7\b)(?=.*\bOTR4\b)(?=.*\bGCH3\b)")
q("products_using", "Where is the rail fixture used?", pattern=r"(?s)(?=.*\bOTR4\b)(?=.*\bGCH3\b)", none=["GDB7"])
q("products_using", "What products need the belt tension gauge?", pattern=r"(?s)(?=.*\bGDB7\b)(?=.*\bGCH3\b)", none=["OTR4"])
q("products_using", "Which assemblies take part p2584?", pattern=r"(?s)(?=.*\bGDB7\b)(?=.*\bOTR4\b)(?=.*\bGCH3\b)")
q("products_using", "The carriage trolley p2589 goes into which products?", pattern=r"(?s)(?=.*\bOTR4\b)(?=.*\bGCH3\b)", none=["GDB7"])
q("products_using", "Which product is the arbor press used on?", pattern=r"\bGDB7\b", none=["OTR4", "GCH3"])
# loose_step
q("loose_step", "On GDB7, which step is the one where the toothed belt gets looped around the sprocket?", all=["Route drive belt"])
q("loose_step", "What tool do you use on GDB7 when teaching the open and close limits?", all=["limit programmer"])
q("loose_step", "In OTR4, which step is where the joiner goes over the seam?", all=["Fit rail joiner"])
q("loose_step", "What tool is used on OTR4 for knocking the end stops in?", all=["rubber mallet"])
q("loose_step", "On GCH3, which step is the bit where the chain sag is adjusted?", all=["Set chain tension"])
q("loose_step", "GCH3: what tool is used when hooking the chain to the trolley?", all=["chain hook"])
# part_ref
q("part_ref", "What is p2583 used for?", pattern=r"belt")
q("part_ref", "How many of p2584 go into the OTR4?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "How many p2591 does an OTR4 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "In which step of GCH3 is p2595 fitted?", all=["Set chain tension"])
q("part_ref", "What is part p2593?", pattern=r"idler pulley")
# refuse
q("refuse", "What torque should the M6 screws on GDB7 be tightened to?", refuse=True)
q("refuse", "How long does it take to set the chain tension on GCH3?", refuse=True)
q("refuse", "What is the total cycle time of GCH3?", refuse=True)
q("refuse", "Who is the supplier of the DC drive motor?", refuse=True)
q("refuse", "What is the maximum allowed gap when checking OTR4 rail straightness?", refuse=True)
q("refuse", "How many openers per shift does the GDB7 line make?", refuse=True)
q("refuse", "What is the unit cost of the OTR4 rail joiner?", refuse=True)
q("refuse", "Which firmware version is loaded onto the GDB7 logic board?", refuse=True)

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
