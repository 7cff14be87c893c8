"""Write questions.jsonl of the blind423 held-out set (run from this folder).

    python make_questions.py

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prod(*ids_or_kinds):
    """Whole-word lookahead for every product (its ID or its kind)."""
    return "(?s)" + "".join(f"(?=.*(?:{alt}))" for alt in ids_or_kinds)


TSA4 = r"\btsa4\b|center bearing anchor"
SLD8 = r"\bsld8\b|standard-lift"
WCA6 = r"\bwca6\b|winding cone"
HLD2 = r"\bhld2\b|high-lift"

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---------------------------------------------------------------- first_last (6)
q("first_last", "I've got an installer on the line, he's holding the TSA4 center anchor bracket card. "
  "What's the very first thing that gets done on it?", all=["Clamp anchor plate"])
q("first_last", "She's wrapping up a TSA4 bracket on the bench and wants to know which operation is the "
  "last one before it goes in the box.", all=["Final inspection"])
q("first_last", "Guy's about to start a standard-lift drum, the SLD8. Which op does he kick off with?",
  all=["Load drum shell"])
q("first_last", "Winding cone WCA6: he wants to know which step finishes the cone, so he knows when "
  "he can call it done.", all=["Mark wind direction"])
q("first_last", "New hire on the high-lift drum line, HLD2. Where does she start, what's step one?",
  all=["Load drum body"])
q("first_last", "For the HLD2 high-lift drum, what's the closing operation of the whole job?",
  all=["Spin test"])

# ---------------------------------------------------------------- product_tools (5)
q("product_tools", "He's loading his cart for a run of TSA4 anchor brackets and wants every tool the job "
  "calls for, the full list please.",
  all=["welding fixture", "MIG welder", "arbor press", "punch press", "torque wrench", "spray gun"])
q("product_tools", "She's setting up a station for the SLD8 cable drum. Which tools does that routing need, "
  "all of them?",
  all=["drum nest", "hand reamer", "arbor press", "tapping machine", "hex key", "torque wrench",
       "cable winder", "balancing stand"])
q("product_tools", "Quick one from the field: what tooling do I need on hand to build the WCA6 spring "
  "winding cone, start to finish?",
  all=["cone chuck", "drill press", "arbor press", "ring pliers", "torque wrench", "paint marker"])
q("product_tools", "He's heading to the high-lift drum cell. What tools are used across the HLD2 steps?",
  all=["drum nest", "bushing driver", "hex key", "cable winder", "retainer pliers", "balancing stand"])
q("product_tools", "She's asking whether the HLD2 high-lift drum needs the arbor press at any step.",
  yes=False)

# ---------------------------------------------------------------- product_parts (4)
q("product_parts", "He wants the complete parts list for one TSA4 center bearing anchor bracket, part "
  "numbers included.", ids=["p12400", "p12401", "p12402", "p12403", "p12404", "p12405"])
q("product_parts", "Kitting the SLD8 standard-lift drum — which parts go into it? She needs the numbers.",
  ids=["p12404", "p12406", "p12407", "p12408", "p12409", "p12410", "p12411"])
q("product_parts", "What parts does the WCA6 winding cone consume? Part numbers, please, he's at the "
  "stockroom window.", ids=["p12412", "p12413", "p12414", "p12415"])
q("product_parts", "For the high-lift drum HLD2, list me everything that gets assembled in, with part "
  "numbers.", ids=["p12416", "p12417", "p12408", "p12411", "p12418"])

# ---------------------------------------------------------------- before_after (7)
q("before_after", "On the TSA4 he's ready to bolt the stationary cone on. Which steps have to be finished "
  "immediately before that one can start?",
  all=["Press center bearing", "Punch mounting slots"], none=["Prime weld seams"])
q("before_after", "She wants to prime the weld seams on a TSA4 but the center bearing hasn't been pressed "
  "yet. Does the priming have to wait for the bearing press?", yes=False)
q("before_after", "Before final inspection on the TSA4 bracket, what all has to be done? Everything "
  "upstream of it, not just the last one.",
  all=["Clamp anchor plate", "Weld bearing cup", "Press center bearing", "Punch mounting slots",
       "Bolt stationary cone", "Prime weld seams"])
q("before_after", "He's just loaded the drum shell on an SLD8 (op 10). Which ops can follow directly "
  "from there?",
  all=["Ream shaft bore", "Tap set screw holes", "Press cable anchor pin"],
  none=["Press drum bushing", "Fit set screws", "Balance check"])
q("before_after", "SLD8 question: does the shaft bore have to be reamed before anyone bolts the hub "
  "flange on, even if it's not the step right before?", yes=True)
q("before_after", "The winding bar holes are drilled on his WCA6. What's the next step that depends "
  "directly on the drilling?", all=["Fit spring clamp ring"],
  none=["Press shaft sleeve"])
q("before_after", "On the high-lift drum, HLD2, she's just put the set screws in. What comes right after "
  "that?", all=["Wind lift cable"], none=["Snap cable retainer", "Spin test"])

# ---------------------------------------------------------------- times (7)
q("times", "How long is step 2 on the TSA4 supposed to take? He thinks he's slow on it.",
  pattern=r"\b120\b|\b2(?:\.0)? ?min")
q("times", "What's the total work content for one TSA4 anchor bracket, all steps added up?",
  pattern=r"\b415\b|6 ?min(?:utes?)?,? (?:and )?55")
q("times", "She wants the standard time for tapping the set screw holes on the SLD8 drum.",
  pattern=r"\b50\b")
q("times", "On the SLD8 routing, how much time is given for op 70?", pattern=r"\b40\b")
q("times", "Add up the SLD8 routing for him — total time for one drum?",
  pattern=r"\b325\b|5 ?min(?:utes?)?,? (?:and )?25")
q("times", "How long should winding the cable onto the HLD2 high-lift drum take?",
  pattern=r"\b90\b|1\.5 ?min")
q("times", "What does the whole HLD2 job come to, time-wise, from loading the body to the spin test?",
  pattern=r"\b265\b|4 ?min(?:utes?)?,? (?:and )?25")

# ---------------------------------------------------------------- counts (6)
q("counts", "How many steps are there on the TSA4 bracket routing?", pattern=r"\b(?:7|seven)\b")
q("counts", "She's counting ops on the SLD8 sheet — how many operations in total?",
  pattern=r"\b(?:9|nine)\b")
q("counts", "And the HLD2 high-lift drum, how many steps is that job?", pattern=r"\b(?:6|six)\b")
q("counts", "How many different tools does he need for the WCA6 cone?", pattern=r"\b(?:6|six)\b")
q("counts", "Count of distinct tools on the SLD8 drum routing? The arbor press only counts once.",
  pattern=r"\b(?:8|eight)\b")
q("counts", "How many different part numbers go into a TSA4 bracket?", pattern=r"\b(?:6|six)\b")

# ---------------------------------------------------------------- products_using (6)
q("products_using", "Our torque wrench is going out for calibration. Which products use it?",
  pattern=prod(TSA4, SLD8, WCA6), none=["HLD2", "high-lift"])
q("products_using", "The arbor press is down for a seal repair — which of our products need it?",
  pattern=prod(TSA4, SLD8, WCA6), none=["HLD2", "high-lift"])
q("products_using", "He lost his hex key. Which products call for one?",
  pattern=prod(SLD8, HLD2), none=["TSA4", "WCA6", "anchor bracket", "winding cone"])
q("products_using", "We're short on the M8 flange bolts, p12404. Which products take them?",
  pattern=prod(TSA4, SLD8), none=["HLD2", "WCA6", "high-lift", "winding cone"])
q("products_using", "The lift cable p12411 is on backorder — what does that hold up?",
  pattern=prod(SLD8, HLD2), none=["TSA4", "WCA6", "anchor bracket", "winding cone"])
q("products_using", "Balancing stand is being moved to the other building. Which products use it?",
  pattern=prod(SLD8, HLD2), none=["TSA4", "WCA6", "anchor bracket", "winding cone"])

# ---------------------------------------------------------------- loose_step (6)
q("loose_step", "On the TSA4, the bit where they punch the slots for the lag bolts — which step number "
  "is that and what's it called?", all=["Punch mounting slots"], pattern=r"\b4\b")
q("loose_step", "He's at the part of the TSA4 where primer gets sprayed over the welds. What tool is that "
  "done with?", all=["spray gun"])
q("loose_step", "SLD8: the step where the little pin for the cable gets pressed into the flange. Which "
  "operation is that?", all=["Press cable anchor pin"])
q("loose_step", "On the winding cone, the step where you paint the red arrow on the collar — what does she "
  "use for it?", all=["paint marker"])
q("loose_step", "WCA6, the step where the clamp ring gets spread over the tail of the cone. Which step "
  "is that?", all=["Fit spring clamp ring"])
q("loose_step", "On the HLD2, the bit where the retainer clips over the start of the groove — which part "
  "number goes on there?", ids=["p12418"])

# ---------------------------------------------------------------- part_ref (5)
q("part_ref", "He's holding a bag marked p12409. What is it and where does it go?",
  all=["cable anchor pin"])
q("part_ref", "How many of p12404 go on one TSA4 bracket?", pattern=r"\b(?:2|two)\b")
q("part_ref", "p12415 on the WCA6 — which step uses it and how many?", all=["Tighten clamp bolts"],
  pattern=r"\b(?:2|two)\b")
q("part_ref", "What's part p12403?", all=["stationary spring cone"])
q("part_ref", "At which step of the high-lift drum HLD2 does p12408 go in?", all=["Insert set screws"],
  none=["Fit set screws"])

# ---------------------------------------------------------------- refuse (8)
q("refuse", "What torque do the cone bolts on the TSA4 bracket get tightened to? He needs the number "
  "in foot-pounds.", refuse=True)
q("refuse", "How long is drilling the winding bar holes on the WCA6 supposed to take?", refuse=True)
q("refuse", "What's the total build time for one WCA6 winding cone?", refuse=True)
q("refuse", "What diameter is the lift cable on the HLD2, and who supplies it?", refuse=True)
q("refuse", "She's asking what the first step is on the TSA6 anchor bracket.", refuse=True)
q("refuse", "Which shielding gas does he run on the MIG welder for the TSA4 bearing cup weld?",
  refuse=True)
q("refuse", "What imbalance reading is acceptable at the SLD8 balance check before the drum is "
  "rejected?", refuse=True)
q("refuse", "What drill bit size is used for the winding bar holes on the cone?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
