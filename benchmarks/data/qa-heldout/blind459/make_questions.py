"""Write questions.jsonl of the blind459 held-out set (run from this folder).

    /path/to/.venv/bin/python make_questions.py

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
With --check, every expectation is scored by score_expect against a hand-written reference
answer (REF), and refusal questions are checked to hold no part ID.
"""

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
PRODUCTS = ("SLC21", "BUN38", "CVL54", "UAD67")


def products(*names):
    """Whole-word lookahead pattern for every product named; the others must not appear."""
    pat = "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)
    return {"pattern": pat, "none": [p for p in PRODUCTS if p not in names]}


Q = []


def q(category, question, ref=None, **expect):
    Q.append({"category": category, "question": question, "expect": expect, "_ref": ref})


# ---- first_last (6)
q("first_last", "I'm setting up the bench for the SLC21 clamp-ring lid. What's the very first thing that gets done?",
  "Step 1, Load lid blank.", all=["Load lid blank"])
q("first_last", "On the BUN38 barrel union, which job closes out the routing?",
  "Pressure test (step 7).", all=["Pressure test"])
q("first_last", "clear-view lid CVL54 - which operation do we start with?",
  "Load lid dome.", all=["Load lid dome"])
q("first_last", "What's the last thing that happens to a UAD67 adapter before it leaves the station?",
  "Flow check, step 7.", all=["Flow check"])
q("first_last", "Where does assembly of the threaded barrel union BUN38 begin?",
  "Clamp union tail.", all=["Clamp union tail"])
q("first_last", "Final op on the CVL54 strainer lid?",
  "Leak test.", all=["Leak test"])

# ---- product_tools (5)
q("product_tools", "I'm kitting a tool cart for the SLC21 lid cell. Which tools does the whole job need?",
  "lid fixture, O-ring pick, insert press, torque driver, leak test bench",
  all=["lid fixture", "O-ring pick", "insert press", "torque driver", "leak test bench"])
q("product_tools", "What tooling do I have to have at the station to build a BUN38 union from start to finish?",
  "union vise, O-ring pick, nut guide, cement applicator, strap wrench, leak test bench",
  all=["union vise", "O-ring pick", "nut guide", "cement applicator", "strap wrench", "leak test bench"])
q("product_tools", "list every tool used on CVL54 please",
  "lid fixture, O-ring pick, torque driver, snap pliers, label roller, leak test bench",
  all=["lid fixture", "O-ring pick", "torque driver", "snap pliers", "label roller", "leak test bench"])
q("product_tools", "We're moving the UAD67 adapter to another line. Which tools have to go with it?",
  "union vise, O-ring pick, hinge pin press, strap wrench, nut guide, torque driver, flow test rig",
  all=["union vise", "O-ring pick", "hinge pin press", "strap wrench", "nut guide", "torque driver", "flow test rig"])
q("product_tools", "Does anyone building the SLC21 lid ever need the union vise?",
  "No, SLC21 uses lid fixture, O-ring pick, insert press, torque driver and leak test bench.", yes=False)

# ---- product_parts (4)
q("product_parts", "Which part numbers do I need to pull from stores for one SLC21 lid?",
  "p13000, p13001, p13002 (2), p13003, p13004 (2)",
  ids=["p13000", "p13001", "p13002", "p13003", "p13004"])
q("product_parts", "Give me the complete parts list for the BUN38 barrel union.",
  "p13005, p13006, p13007, p13008, p13009, p13010",
  ids=["p13005", "p13006", "p13007", "p13008", "p13009", "p13010"])
q("product_parts", "What goes into a CVL54 clear lid, part by part?",
  "p13011, p13001, p13012, p13013 (2), p13014",
  ids=["p13011", "p13001", "p13012", "p13013", "p13014"])
q("product_parts", "For a UAD67 pump union adapter, what components are consumed?",
  "p13015, p13006, p13016, p13017, p13018, p13007, p13019",
  ids=["p13015", "p13006", "p13016", "p13017", "p13018", "p13007", "p13019"])

# ---- before_after (7)
q("before_after", "Before I can put the clamp ring on an SLC21, what has to be done right before it?",
  "Fit lid O-ring (2) and Press threaded inserts (3).",
  all=["Fit lid O-ring", "Press threaded inserts"], none=["Fasten ring screws", "Leak test"])
q("before_after", "On BUN38, joining the union halves is waiting on what exactly?",
  "Step 5 waits for Fit union O-ring (2) and Solvent-weld spigot (4).",
  all=["Fit union O-ring", "Solvent-weld spigot"], none=["Tighten union nut", "Pressure test"])
q("before_after", "BUN38: does joining the union halves depend, even indirectly, on sliding the union nut onto the tail first?",
  "Yes: step 5 follows step 4, which follows step 3 (Slide union nut).", yes=True)
q("before_after", "On the UAD67, does the reducer bushing have to wait until the check flap is in?",
  "No, Fit reducer bushing only needs Clamp adapter body.", yes=False)
q("before_after", "Everything that has to be done, directly or not, before the drain plug goes into a UAD67 - what is it?",
  "Clamp adapter body, Fit union O-ring, Install check flap, Fit reducer bushing, Mount union nut.",
  all=["Clamp adapter body", "Fit union O-ring", "Install check flap", "Fit reducer bushing", "Mount union nut"],
  none=["Flow check"])
q("before_after", "CVL54 lid: what's done immediately before the warning label goes on?",
  "Snap handle grips (step 4).", all=["Snap handle grips"], none=["Leak test"])
q("before_after", "Once the lid O-ring is fitted on SLC21, which operation can directly follow it?",
  "Mount clamp ring (step 4).", all=["Mount clamp ring"], none=["Leak test"])

# ---- times (7)
q("times", "How long is the insert pressing step on the SLC21?",
  "Press threaded inserts: 60 s.", pattern=r"\b60\b|\b1 ?min")
q("times", "What's the total assembly time for one SLC21 lid, all steps added up?",
  "330 s.", pattern=r"\b330\b|\b5\.5 ?min")
q("times", "BUN38 step 4, the cementing one: how many seconds is it planned at?",
  "40 s.", pattern=r"\b40\b")
q("times", "How much time does the pressure test on a barrel union BUN38 take?",
  "90 s.", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Can you add up the BUN38 step times for me?",
  "255 s in total.", pattern=r"\b255\b|\b4\.25 ?min")
q("times", "UAD67, step 3 - how long?",
  "Install check flap: 90 s.", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "What's the full work content of a UAD67 adapter, in seconds?",
  "420 s.", pattern=r"\b420\b")

# ---- counts (6)
q("counts", "How many steps are there in the BUN38 instruction?", "7 steps.", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does a CVL54 lid go through?", "6 operations.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does the UAD67 need altogether?", "7 tools.", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct part numbers are there on the SLC21?", "5 part numbers.", pattern=r"\b5\b|\bfive\b")
q("counts", "Counting every single piece, quantities included, how many parts make up one SLC21?",
  "7 pieces.", pattern=r"\b7\b|\bseven\b")
q("counts", "how many tools on the BUN38 list", "6 tools.", pattern=r"\b6\b|\bsix\b")

# ---- products_using (6)
q("products_using", "Which of our products use the O-ring pick?",
  "SLC21, BUN38, CVL54 and UAD67.", **products("SLC21", "BUN38", "CVL54", "UAD67"))
q("products_using", "We're down to one leak test bench this week. Which products need it?",
  "SLC21, BUN38 and CVL54.", **products("SLC21", "BUN38", "CVL54"))
q("products_using", "Which assemblies is the union vise used on?",
  "BUN38 and UAD67.", **products("BUN38", "UAD67"))
q("products_using", "Where does part p13001 get used, which products?",
  "SLC21 and CVL54 (lid O-ring).", **products("SLC21", "CVL54"))
q("products_using", "Which products need the union nut p13007?",
  "BUN38 and UAD67.", **products("BUN38", "UAD67"))
q("products_using", "The torque driver is away for calibration. Which products can't we build until it's back?",
  "SLC21, CVL54 and UAD67.", **products("SLC21", "CVL54", "UAD67"))

# ---- loose_step (6)
q("loose_step", "On SLC21, which step is the one where the brass bits get pushed into the bosses?",
  "Press threaded inserts (step 3).", all=["Press threaded inserts"])
q("loose_step", "BUN38: the step where the pipe gets glued into the socket, what's it called and what tool is used?",
  "Solvent-weld spigot, with the cement applicator.", all=["Solvent-weld spigot", "cement applicator"])
q("loose_step", "In the UAD67 work instruction, which step puts in the little one-way flap?",
  "Install check flap.", all=["Install check flap"])
q("loose_step", "CVL54: in which step does the operator click the grips onto the ribs, and with what tool?",
  "Snap handle grips, snap pliers.", all=["Snap handle grips", "snap pliers"])
q("loose_step", "On UAD67, the job where the threaded reducer goes into the outlet end - how long does it take?",
  "Fit reducer bushing: 60 s.", pattern=r"\b60\b|\b1 ?min")
q("loose_step", "Which CVL54 step deals with the sticker?",
  "Apply warning label (step 5).", all=["Apply warning label"])

# ---- part_ref (5)
q("part_ref", "What is p13016 for?", "The check flap, fitted in Install check flap on UAD67.", all=["check flap"])
q("part_ref", "How many of p13002 go into one SLC21?", "2 brass threaded inserts.", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p13009 - which step is it used in?", "Solvent-weld spigot (BUN38 step 4).", all=["Solvent-weld spigot"])
q("part_ref", "How many p13013 get fitted on a CVL54?", "2 handle grips.", pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is part p13018 and which product is it in?", "The reducer bushing, on UAD67.",
  all=["reducer bushing", "UAD67"])

# ---- refuse (8): nothing in docs/ answers these
q("refuse", "What torque do the SLC21 ring screws get tightened to?", refuse=True)
q("refuse", "How long does the leak test on a CVL54 take?", refuse=True)
q("refuse", "What test pressure is used for the BUN38 pressure test?", refuse=True)
q("refuse", "Who supplies the clear dome for the CVL54?", refuse=True)
q("refuse", "What's the cycle time of the KVL8 strainer lid?", refuse=True)
q("refuse", "Which primer brand should we use on the BUN38 socket?", refuse=True)
q("refuse", "What flow rate does a UAD67 have to pass in its flow check?", refuse=True)
q("refuse", "Are the SLC21 stainless screws grade 304 or 316?", refuse=True)


def check() -> int:
    sys.path.insert(0, str(HERE.parents[3]))
    from assemplanner.bench.qa import PART_ID, score_expect

    bad = 0
    for row in Q:
        if row["expect"].get("refuse"):
            verdict = "correct" if not PART_ID.search(row["question"]) else "part ID in a refusal question"
            verdict2 = score_expect(row["expect"], "The documents do not say.", False)
            verdict = verdict if verdict2 == "correct" else verdict2
        else:
            verdict = score_expect(row["expect"], row["_ref"], True)
        if verdict != "correct":
            bad += 1
            print(verdict, row["question"], row["_ref"])
    return bad


if __name__ == "__main__":
    if "--check" in sys.argv:
        n = check()
        print(f"{len(Q)} questions, {n} failing")
        sys.exit(1 if n else 0)
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps({k: row[k] for k in ("category", "question", "expect")}) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))
