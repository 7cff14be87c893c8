"""Write questions.jsonl of the blind489 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; products as whole-word patterns; part lists as exact id sets).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what do we kick off rkt3 with?", all=["Press kingpin"])
q("first_last", "last op on dkt2??", all=["Action check"])
q("first_last", "tsp6 - 1st thing the op does", all=["Clamp stopper"])
q("first_last", "ats4 whats the final step before it leaves the bench", all=["Thread check"])
q("first_last", "rkt3 wraps up w/ what", all=["Swing test"])
q("first_last", "opening op on the derby truck dkt2 pls", all=["Clamp baseplate"])

# product_tools (5)
q("product_tools", "what tools do i need out for rkt3",
  all=["arbor press", "cup seating tool", "assembly fixture", "cushion pliers", "torque wrench", "truck test rig"])
q("product_tools", "tool list dkt2 pls",
  all=["bench vise", "arbor press", "truck jig", "cushion pliers", "torque wrench", "speed ring pusher",
       "truck test rig"])
q("product_tools", "which tools on the tsp6 toe stop line",
  all=["stopper fixture", "arbor press", "trimming knife", "socket driver", "nut runner", "thread gauge"])
q("product_tools", "ats4 tooling - everything the station needs",
  all=["stopper fixture", "plug press", "hex key", "height gauge", "nut runner", "torque wrench", "thread gauge"])
q("product_tools", "does tsp6 need the torque wrench anywhere?", yes=False)

# product_parts (4)
q("product_parts", "parts list for rkt3?",
  ids=["p13500", "p13501", "p13502", "p13503", "p13504", "p13505", "p13506", "p13507"])
q("product_parts", "what parts go into a dkt2, all of em",
  ids=["p13501", "p13507", "p13508", "p13509", "p13510", "p13511", "p13512"])
q("product_parts", "tsp6 bom", ids=["p13513", "p13514", "p13515", "p13516"])
q("product_parts", "need the ats4 part numbers for the kit cart", ids=["p13516", "p13517", "p13518", "p13519"])

# before_after (7)
q("before_after", "rkt3 - what has to be done before the hanger goes on?",
  all=["Seat pivot cup", "Fit lower cushion"], none=["Fit upper cushion", "Tighten kingpin nut", "Swing test"])
q("before_after", "on rkt3 what comes straight after seating the pivot cup",
  all=["Mount hanger"], none=["Fit lower cushion", "Press kingpin", "Swing test"])
q("before_after", "tsp6 what needs finishing b4 they tighten the retaining nut",
  all=["Press stem", "Trim flash"], none=["Thread jam nut", "Gauge thread"])
q("before_after", "ats4: everything that must be done before the jam nuts get threaded on, all the way back",
  all=["Clamp housing", "Insert urethane plug", "Fit adjuster stem", "Set stem height"],
  none=["Torque jam nuts", "Thread check"])
q("before_after", "dkt2 whats next after fitting the bushings",
  all=["Tighten kingpin nut"], none=["Mount hanger", "Press kingpin", "Clamp baseplate"])
q("before_after", "dkt2, which op has to be done right before the speed rings go on",
  all=["Tighten kingpin nut"], none=["Action check", "Clamp baseplate"])
q("before_after", "rkt3 everything downstream of the lower cushion step?",
  all=["Mount hanger", "Fit upper cushion", "Tighten kingpin nut", "Swing test"],
  none=["Seat pivot cup", "Press kingpin"])

# times (7)
q("times", "how long is step 6 on rkt3", pattern=r"\b60\b|\b1 min")
q("times", "swing test time on rkt3?", pattern=r"\b90\b|\b1\.5 min")
q("times", "rkt3 total build time", pattern=r"\b280\b")
q("times", "dkt2 fit bushings - how many secs", pattern=r"\b40\b")
q("times", "whole dkt2 start to finish how long", pattern=r"\b240\b|\b4 min")
q("times", "total labour time ats4?", pattern=r"\b360\b|\b6 min")
q("times", "how long to torque up the jam nuts on the ats4", pattern=r"\b60\b|\b1 min")

# counts (6)
q("counts", "how many steps in rkt3", pattern=r"\b7\b|\bseven\b")
q("counts", "tsp6 # of ops?", pattern=r"\b6\b|\bsix\b")
q("counts", "how many different part numbers on dkt2", pattern=r"\b7\b|\bseven\b")
q("counts", "ats4 how many distinct parts", pattern=r"\b4\b|\bfour\b")
q("counts", "how many different tools does rkt3 use", pattern=r"\b6\b|\bsix\b")
q("counts", "how many speed rings per dkt2", pattern=r"\b4\b|\bfour\b")

# products_using (6)
q("products_using", "which products use the arbor press", pattern=products("rkt3", "dkt2", "tsp6"), none=["ats4"])
q("products_using", "torque wrench - what builds need it?", pattern=products("rkt3", "dkt2", "ats4"), none=["tsp6"])
q("products_using", "who uses the truck test rig", pattern=products("rkt3", "dkt2"), none=["tsp6", "ats4"])
q("products_using", "thread gauge is going out for calibration, which products does that hit",
  pattern=products("tsp6", "ats4"), none=["rkt3", "dkt2"])
q("products_using", "what products is kingpin p13501 used in", pattern=products("rkt3", "dkt2"), none=["tsp6", "ats4"])
q("products_using", "we're short on p13516, which products are affected?",
  pattern=products("tsp6", "ats4"), none=["rkt3", "dkt2"])

# loose_step (6)
q("loose_step", "rkt3 which step is the one where the nut gets cranked down", pattern=r"Tighten kingpin nut|step 6\b")
q("loose_step", "on tsp6 where do we cut the extra rubber off the lip", pattern=r"Trim flash|step 3\b")
q("loose_step", "dkt2 the step where the little rings slide onto the axles?", pattern=r"Fit speed rings|step 6\b")
q("loose_step", "ats4 which op is dialing in how far the stem sticks out", pattern=r"Set stem height|step 4\b")
q("loose_step", "what tool for the bit on ats4 where the plug gets pushed into the housing", all=["plug press"])
q("loose_step", "rkt3 how long is the bit where we rock the hanger side to side and check it comes back",
  pattern=r"\b90\b|\b1\.5 min")

# part_ref (5)
q("part_ref", "what's p13519 for", all=["adjuster stem"])
q("part_ref", "how many p13506 go in one rkt3 total", pattern=r"\b2\b|\btwo\b")
q("part_ref", "which step is p13511 fitted at", all=["Fit bushings"])
q("part_ref", "p13507 - what is it", all=["kingpin nut"])
q("part_ref", "qty of p13516 on an ats4?", pattern=r"\b2\b|\btwo\b")

# refuse (8): nothing in the documents answers these
q("refuse", "tsp6 how long start to finish?", refuse=True)
q("refuse", "torque spec for the kingpin nut on rkt3? need the Nm", refuse=True)
q("refuse", "who supplies the urethane plugs for ats4", refuse=True)
q("refuse", "what durometer are the rkt3 cushions", refuse=True)
q("refuse", "what colour is the tsp6 stopper supposed to be", refuse=True)
q("refuse", "first op on the tsq8 toe stop?", refuse=True)
q("refuse", "unit cost of a dkt2?", refuse=True)
q("refuse", "what thread size is the ats4 adjuster stem", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    print(len(Q), "questions")
