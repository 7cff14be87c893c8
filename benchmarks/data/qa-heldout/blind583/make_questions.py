"""Write questions.jsonl of the blind583 held-out set (run from this folder).

Expectations follow docs/ as `kb ingest` / `kb show <ID> --json` read them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A whole-word pattern that needs every product ID somewhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "what is first thing we do on GST6?", {"all": ["Cut strap webbing"]}),
    ("first_last", "GST6 last step which one", {"all": ["Pull test"]}),
    ("first_last", "With what operation trigger strap TSL9 is starting?", {"all": ["Load grip shell"]}),
    ("first_last", "tsl9 is finish with which step?", {"all": ["Release test"]}),
    ("first_last", "first operation for the basket lock BLA2 please", {"all": ["Clamp pole tip"]}),
    ("first_last", "PBK4, what we do at the very end?", {"all": ["Spin test"]}),
    # product_tools (5)
    ("product_tools", "which tools I need for GST6?",
     {"all": ["hot knife", "sewing machine", "threading needle", "rivet press", "heat press", "pull tester"]}),
    ("product_tools", "tool list of the trigger strap pls",
     {"all": ["grip fixture", "latch press", "spring hook", "rivet press", "release gauge"]}),
    ("product_tools", "What tools are use in BLA2 assembly?",
     {"all": ["tip vise", "collar press", "ball tweezers", "basket mandrel", "ring wrench", "pull tester"]}),
    ("product_tools", "tell me all the tool for powder basket lock",
     {"all": ["basket fixture", "collar press", "ball tweezers", "spring hook", "clip pliers", "spin tester"]}),
    ("product_tools", "do we need the rivet press for BLA2?", {"yes": False}),
    # product_parts (4)
    ("product_parts", "what parts goes in GST6?",
     {"ids": ["p15060", "p15061", "p15062", "p15063", "p15064", "p15065"]}),
    ("product_parts", "give me part numbers of TSL9, all",
     {"ids": ["p15064", "p15066", "p15067", "p15068", "p15069", "p15070", "p15071"]}),
    ("product_parts", "BLA2 which parts are there", {"ids": ["p15072", "p15073", "p15074", "p15075", "p15076"]}),
    ("product_parts", "parts list for PBK4", {"ids": ["p15073", "p15074", "p15077", "p15078", "p15079"]}),
    # before_after (7)
    ("before_after", "GST6: what must be done before we rivet the strap anchor?",
     {"all": ["Sew padding", "Thread adjuster buckle"], "none": ["Print logo", "Pull test"]}),
    ("before_after", "in GST6 what come right after sew padding?",
     {"all": ["Rivet strap anchor", "Print logo"], "none": ["Thread adjuster buckle"]}),
    ("before_after", "TSL9, before clip loop into grip which ops must be finished? all of them",
     {"all": ["Load grip shell", "Insert trigger latch", "Fit return spring", "Rivet loop clip"],
      "none": ["Press end cap", "Release test"]}),
    ("before_after", "after rivet loop clip on TSL9, what is next?",
     {"all": ["Clip loop into grip"], "none": ["Fit return spring", "Insert trigger latch"]}),
    ("before_after", "what step has to be done before fitting the snow basket on BLA2?",
     {"all": ["Clamp pole tip"], "none": ["Press lock collar", "Insert detent balls"]}),
    ("before_after", "BLA2 everything that need to be ready before twist lock ring?",
     {"all": ["Clamp pole tip", "Press lock collar", "Insert detent balls", "Fit snow basket"],
      "none": ["Pull-off test"]}),
    ("before_after", "PBK4 which step is just before fit wave spring",
     {"all": ["Insert detent balls"], "none": ["Snap retaining clip", "Spin test"]}),
    # times (7)
    ("times", "how long take step 2 of GST6?", {"pattern": r"\b90\b|\b1[.,]5\s*min"}),
    ("times", "GST6 total time for all the steps?", {"pattern": r"\b370\b|\b6 min 10"}),
    ("times", "time for pull test in gst6", {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "TSL9 how many second is op 40?", {"pattern": r"\b45\b"}),
    ("times", "whole routing of TSL9 takes how much time?", {"pattern": r"\b215\b|\b3 min 35"}),
    ("times", "PBK4 the clip snapping in the groove, how long?", {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "total assembly time of the powder basket lock", {"pattern": r"\b220\b|\b3 min 40"}),
    # counts (6)
    ("counts", "how many steps in TSL9?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "PBK4 has how many steps", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different parts BLA2 have?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many hollow rivet go in one GST6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "number of different tools TSL9 needs?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "count the tools for PBK4", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using (6)
    ("products_using", "which products use rivet press?",
     {"pattern": both("GST6", "TSL9"), "none": ["BLA2", "PBK4"]}),
    ("products_using", "where we use the pull tester, on which product?",
     {"pattern": both("GST6", "BLA2"), "none": ["TSL9", "PBK4"]}),
    ("products_using", "what products are needing the collar press",
     {"pattern": both("BLA2", "PBK4"), "none": ["GST6", "TSL9"]}),
    ("products_using", "part p15074 is in which products?",
     {"pattern": both("BLA2", "PBK4"), "none": ["GST6", "TSL9"]}),
    ("products_using", "hollow rivets p15064, which product use them",
     {"pattern": both("GST6", "TSL9"), "none": ["BLA2", "PBK4"]}),
    ("products_using", "spring hook is used on what products?",
     {"pattern": both("TSL9", "PBK4"), "none": ["GST6", "BLA2"]}),
    # loose_step (6)
    ("loose_step", "GST6, the step where they put the logo on pad, how it is called?", {"all": ["Print logo"]}),
    ("loose_step", "in TSL9 which tool for where the end cap is pushed on top?", {"all": ["latch press"]}),
    ("loose_step", "BLA2: the step the basket go onto the tip, what tool?", {"all": ["basket mandrel"]}),
    ("loose_step", "PBK4 the bit where spring is laid over the balls, which step is that?",
     {"all": ["Fit wave spring"]}),
    ("loose_step", "TSL9 - the step when you fold webbing around the clip, name?", {"all": ["Rivet loop clip"]}),
    ("loose_step", "in GST6 where webbing is going through the buckle, how long it take?",
     {"pattern": r"\b40\b"}),
    # part_ref (5)
    ("part_ref", "what is p15062?", {"all": ["adjuster buckle"]}),
    ("part_ref", "p15069 is for what?", {"all": ["loop clip"]}),
    ("part_ref", "how many p15064 in GST6?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "in which step p15076 is used?", {"all": ["Twist lock ring"]}),
    ("part_ref", "p15074 how many in the PBK4?", {"pattern": r"\b3\b|\bthree\b"}),
    # refuse (8)
    ("refuse", "how long take the BLA2 pull-off test?", {"refuse": True}),
    ("refuse", "what torque for the lock ring on BLA2?", {"refuse": True}),
    ("refuse", "which colour is the GST6 webbing?", {"refuse": True}),
    ("refuse", "who is supplier of the trigger latch?", {"refuse": True}),
    ("refuse", "PBK4 spin test run at how many rpm?", {"refuse": True}),
    ("refuse", "what are the steps of product ZKR5?", {"refuse": True}),
    ("refuse", "TSL9 release test, what pull force?", {"refuse": True}),
    ("refuse", "how heavy is the snow basket?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, question, expect in Q:
            f.write(json.dumps({"category": cat, "question": question, "expect": expect}) + "\n")


if __name__ == "__main__":
    main()
