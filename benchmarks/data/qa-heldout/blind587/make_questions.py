"""Write questions.jsonl of the blind587 held-out set (run from this folder).

Every expectation follows the committed documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored; minute forms accepted where a minute answer is natural).
Products: SJH4 (scissor jack screw housing), JSP3 (jack saddle pad), TSP8 (trolley jack saddle pad,
no times, document order), BJH6 (bottle jack screw housing).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(pid: str) -> str:
    """A look-ahead that needs the product ID as a whole word."""
    return rf"(?=.*\b{pid}\b)"


def products(*pids: str) -> str:
    return "(?s)" + "".join(w(p) for p in pids)


OTHERS = {"SJH4", "JSP3", "TSP8", "BJH6"}

Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "um what's the very first thing we do on sjh4", all=["Clamp housing"])
q("first_last", "so like how does the jsp3 saddle pad finish up whats the last operation", all=["Pull-off test"])
q("first_last", "first step on the tsp8 pad", all=["Mount saddle plate"])
q("first_last", "okay uh when we're wrapping up a tsp8 what's the final job", all=["Visual check"])
q("first_last", "where do you start on the bjh6 housing", all=["Clamp housing tube"])
q("first_last", "bjh6 um what's the last thing that happens before it goes off the bench", all=["Fit dust cap"])

# product_tools (5)
q("product_tools", "give me all the tools i need for sjh4",
  all=["holding fixture", "arbor press", "grease gun", "thread guide", "open-end spanner", "torque wrench",
       "stroke test rig"])
q("product_tools", "um what tooling does the jsp3 station need like everything",
  all=["cup nest", "solvent dispenser", "arbor press", "adhesive dispenser", "curing oven", "pull tester"])
q("product_tools", "which tools are used on the trolley jack pad tsp8",
  all=["assembly fixture", "arbor press", "adhesive dispenser", "clip pliers", "feeler gauge"])
q("product_tools", "list out the tools for building a bjh6 start to finish",
  all=["vice fixture", "arbor press", "bearing driver", "grease gun", "T-handle wrench", "torque wrench",
       "load test press", "cap pusher"])
q("product_tools", "do we need a torque wrench anywhere on tsp8", yes=False)

# product_parts (4)
q("product_parts", "what parts go into sjh4 all of them with part numbers",
  ids=["p15120", "p15121", "p15122", "p15123", "p15124", "p15125", "p15126"])
q("product_parts", "uh jsp3 parts list please", ids=["p15127", "p15128", "p15129", "p15130"])
q("product_parts", "what components do i have to pick for one tsp8",
  ids=["p15132", "p15133", "p15129", "p15134", "p15135"])
q("product_parts", "bill of materials for the bottle jack housing bjh6",
  ids=["p15136", "p15137", "p15121", "p15122", "p15138", "p15131", "p15126", "p15139"])

# before_after (8)
q("before_after", "on sjh4 what has to be done before we thread the lead screw in",
  all=["Press thrust bearing", "Grease lead screw"], none=["Fit trunnion nut", "Fix end cap", "Stroke test"])
q("before_after", "like everything that needs finishing before the end cap goes on sjh4",
  all=["Clamp housing", "Press thrust bearing", "Grease lead screw", "Thread lead screw", "Fit trunnion nut"],
  none=["Stroke test"])
q("before_after", "jsp3 once the cup recess is cleaned what's next", all=["Apply adhesive"],
  none=["Cure bond", "Pull-off test"])
q("before_after", "what do i need done before the rubber pad gets pushed in on jsp3",
  all=["Press centring pin", "Apply adhesive"], none=["Cure bond", "Pull-off test"])
q("before_after", "bjh6 after the tube's clamped um which steps can start",
  all=["Press drive nut", "Seat thrust bearing", "Grease extension screw"],
  none=["Bolt top flange", "Fit dust cap"])
q("before_after", "what all has to be complete before the load test on bjh6",
  all=["Clamp housing tube", "Press drive nut", "Seat thrust bearing", "Grease extension screw",
       "Run in extension screw", "Bolt top flange"], none=["Fit dust cap"])
q("before_after", "tsp8 what comes right before the retaining clips go on", all=["Lay rubber pad"],
  none=["Visual check"])
q("before_after", "on tsp8 does the glue go on before the rubber pad is laid", yes=True)

# times (7)
q("times", "how long is step four on sjh4", pattern=r"\b90\b|1\.5\s*min")
q("times", "whats the total assembly time for one sjh4",
  pattern=r"\b440\b|7\s*min(ute)?s?\s*(and\s*)?20")
q("times", "um how long does the jsp3 sit in the oven for the cure", pattern=r"\b180\b|\b3\s*min|three min")
q("times", "total time to build a jsp3 saddle pad", pattern=r"\b380\b")
q("times", "bjh6 step three how many seconds", pattern=r"\b45\b")
q("times", "how long does it take to bolt the top flange on the bjh6", pattern=r"\b75\b|1\.25\s*min")
q("times", "add up all the times for bjh6 what do we get", pattern=r"\b480\b|\b8\s*min|eight min")

# counts (6)
q("counts", "how many steps in the sjh4 routing", pattern=r"\b(7|seven)\b")
q("counts", "how many different tools does bjh6 use", pattern=r"\b(8|eight)\b")
q("counts", "um how many different part numbers are on tsp8", pattern=r"\b(5|five)\b")
q("counts", "jsp3 how many different tools is that", pattern=r"\b(6|six)\b")
q("counts", "number of operations for tsp8", pattern=r"\b(6|six)\b")
q("counts", "how many parts go into a jsp3", pattern=r"\b(4|four)\b")

# products_using (6)
q("products_using", "which products use the arbor press", pattern=products("SJH4", "JSP3", "TSP8", "BJH6"))
q("products_using", "what jobs need the torque wrench", pattern=products("SJH4", "BJH6"), none=["JSP3", "TSP8"])
q("products_using", "uh where do we use the adhesive dispenser which products",
  pattern=products("JSP3", "TSP8"), none=["SJH4", "BJH6"])
q("products_using", "which products take the thrust bearing p15121", pattern=products("SJH4", "BJH6"),
  none=["JSP3", "TSP8"])
q("products_using", "what products is the bonding adhesive used in", pattern=products("JSP3", "TSP8"),
  none=["SJH4", "BJH6"])
q("products_using", "the m6 cap screws like which products get those", pattern=products("SJH4", "BJH6"),
  none=["JSP3", "TSP8"])

# loose_step (6)
q("loose_step", "on sjh4 the bit where the nut gets run onto the end of the screw what tool is that",
  all=["open-end spanner"])
q("loose_step", "jsp3 the part where they wipe the cup out with alcohol which step is that",
  all=["Clean cup recess"])
q("loose_step", "tsp8 when the bushing gets pushed into the middle of the plate what do they use for that",
  all=["arbor press"])
q("loose_step", "bjh6 how long for the step where the long screw gets wound down through the nut",
  pattern=r"\b90\b|1\.5\s*min")
q("loose_step", "the jsp3 step where they yank on the pad to see if the glue holds what tool",
  all=["pull tester"])
q("loose_step", "bjh6 the bit at the end where the rubber cap gets pushed on top what part number is that",
  ids=["p15139"])

# part_ref (5)
q("part_ref", "what is p15135", all=["retaining clip"])
q("part_ref", "how many of p15126 go on a bjh6", pattern=r"\b(4|four)\b")
q("part_ref", "um p15138 what's that part", all=["extension screw"])
q("part_ref", "which step is p15133 used in", all=["Press swivel bushing"])
q("part_ref", "what's part p15124", all=["trunnion nut"])

# refuse (8): nothing in the documents answers these
q("refuse", "what torque do the cap screws on the bjh6 top flange get tightened to", refuse=True)
q("refuse", "what temperature is the curing oven set to for jsp3", refuse=True)
q("refuse", "how long does a tsp8 take to build in total", refuse=True)
q("refuse", "uh how many seconds is the visual check on tsp8", refuse=True)
q("refuse", "who supplies the rubber pads for jsp3", refuse=True)
q("refuse", "what does the lead screw for sjh4 cost us", refuse=True)
q("refuse", "how many operators do we need to staff the sjh4 line", refuse=True)
q("refuse", "what's the scrap rate on the bjh6 housings this month", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    counts = {}
    for row in Q:
        counts[row["category"]] = counts.get(row["category"], 0) + 1
    print(len(Q), counts)
