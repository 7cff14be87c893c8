"""Write questions.jsonl of the blind569 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


ALL = ["PGH8", "LBC3", "BLC7", "PBS6"]


def others(*ids):
    return [p for p in ALL if p not in ids]


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# ---- first_last (6)
q("first_last", "I've got a new starter on the PGH8 gear head line. He's asking what the very first job is when a housing comes to the bench.",
  all=["Mount gear housing"])
q("first_last", "Technician on planetary gear head PGH8 wants to know what the last operation is before the unit leaves his station.",
  all=["Backlash check"])
q("first_last", "Quick one from the clamp cell: on the lever bowl clamp LBC3, which operation do they start with?",
  all=["Load clamp base"])
q("first_last", "Caller is working on the BLC7 bowl lift clamp. He says he's nearly done and asks what the final step is.",
  all=["Lift function check"])
q("first_last", "For the PBS6 beater shaft, what's step one? The operator says the instruction sheet got wet.",
  all=["Clamp shaft"])
q("first_last", "She's on LBC3 and wants to know how the routing finishes, i.e. what the closing operation is.",
  all=["Clamp force test"])

# ---- product_tools (5)
q("product_tools", "A tech is setting up a station for the PGH8 planetary gear head from scratch. He'd like a list of every tool he needs to have on hand.",
  all=["housing fixture", "arbor press", "carrier mandrel", "planet gear fixture", "grease gun", "torque driver", "backlash gauge"])
q("product_tools", "Tool crib is asking: which tools does the whole LBC3 lever bowl clamp routing call for?",
  all=["clamp nest", "arbor press", "lever jig", "spring hook", "circlip pliers", "torque driver", "force gauge"])
q("product_tools", "We're moving the bowl lift clamp BLC7 to another bench. The lead hand wants to know what tooling has to come along with it.",
  all=["assembly fixture", "lever jig", "arbor press", "circlip pliers", "spring hook", "torque driver", "lift test rig"])
q("product_tools", "Customer's technician builds the PBS6 shaft. He's asking what tools are used across all of its steps.",
  all=["shaft vise", "arbor press", "circlip pliers", "grease gun", "test mandrel"])
q("product_tools", "Someone on the PBS6 beater shaft asked me whether a torque driver is needed anywhere in that process. Is it?",
  yes=False)

# ---- product_parts (4)
q("product_parts", "Stores wants a full parts list for the PGH8 gear head, every part number that goes into it.",
  ids=["p14820", "p14821", "p14822", "p14823", "p14824", "p14825", "p14826", "p14827"])
q("product_parts", "The planner is kitting LBC3 bowl clamps and asks which part numbers she needs to pull.",
  ids=["p14827", "p14828", "p14829", "p14830", "p14831", "p14832", "p14833", "p14834"])
q("product_parts", "He's asking for the parts that make up the bowl lift clamp BLC7 — part numbers please.",
  ids=["p14827", "p14833", "p14835", "p14836", "p14837", "p14838"])
q("product_parts", "What parts are used on the planetary beater shaft PBS6? The caller needs the numbers for a shortage report.",
  ids=["p14822", "p14825", "p14833", "p14839"])

# ---- before_after (7)
q("before_after", "On PGH8, the technician is about to fit the planet gears. He wants to know which operations have to be finished immediately before that.",
  all=["Press ring gear", "Insert planet carrier"], none=["Grease gear train", "Screw on top cover", "Backlash check"])
q("before_after", "PGH8 again: before the planet carrier can go in, what all needs to have been done? He means everything upstream, not just the last one.",
  all=["Mount gear housing", "Press output bearing"], none=["Press ring gear", "Fit planet gears", "Grease gear train"])
q("before_after", "Operator on the lever bowl clamp says the pivot pin is waiting. Which operations does op 50 depend on directly?",
  all=["Fit clamp lever", "Insert detent spring"], none=["Fasten clamp plate", "Clamp force test"])
q("before_after", "For LBC3, she asks what has to be complete before the detent spring can go into the base.",
  all=["Load clamp base"], none=["Press pivot bushings", "Fit clamp lever", "Drive pivot pin"])
q("before_after", "BLC7 bowl lift clamp: the return spring has just been hooked on. What's the next operation after that?",
  all=["Fasten stop screw"], none=["Press bowl pins", "Secure lift lever", "Fit lift lever"])
q("before_after", "On BLC7 he wants the complete list of operations that have to be done, directly or indirectly, before hooking the return spring.",
  all=["Mount lift bracket", "Fit lift lever", "Press bowl pins", "Secure lift lever"], none=["Fasten stop screw", "Lift function check"])
q("before_after", "PBS6 shaft: the circlip's in. What does the operator do right after that?",
  all=["Grease bearing"], none=["Clamp shaft", "Press output bearing"])

# ---- times (7)
q("times", "How long is step 5 on the PGH8 gear head supposed to take? The technician thinks he's running slow on it.",
  pattern=r"\b90\b|\b1\.5 ?min")
q("times", "Industrial engineering is asking for the total assembly time of one PGH8 planetary gear head.",
  pattern=r"\b460\b|\b7 ?min\w*,? (and )?40")
q("times", "What's the sum of all the operation times on the LBC3 lever bowl clamp?",
  pattern=r"\b225\b|\b3 ?min\w*,? (and )?45")
q("times", "On LBC3, how much time is given for the test where they lock a bowl in and check how hard it holds?",
  pattern=r"\b60 ?s|\b60 sec|\b1 ?min|one minute")
q("times", "He's greasing the bearing on the PBS6 shaft and wants to know the standard time for that step.",
  pattern=r"\b30\b|\b0\.5 ?min|half a minute")
q("times", "Planner asks: start to finish, how long does a PBS6 beater shaft take to assemble?",
  pattern=r"\b170\b|\b2 ?min\w*,? (and )?50")
q("times", "For PGH8 the guy doing the backlash reading at the end wants to know how long he's allowed for it.",
  pattern=r"\b120\b|\b2 ?min")

# ---- counts (6)
q("counts", "How many steps are in the PGH8 routing? Trainer wants to know for her training plan.",
  pattern=r"\b(8|eight)\b")
q("counts", "Caller asks how many operations the lever bowl clamp LBC3 goes through.",
  pattern=r"\b(7|seven)\b")
q("counts", "Number of steps on the PBS6 planetary beater shaft?",
  pattern=r"\b(5|five)\b")
q("counts", "For the bowl lift clamp BLC7, she'd like to know how many different tools the process uses in total.",
  pattern=r"\b(7|seven)\b")
q("counts", "How many distinct parts go into one PBS6 shaft assembly, the technician asks.",
  pattern=r"\b(4|four)\b")
q("counts", "BLC7: how many different part numbers does the whole job involve?",
  pattern=r"\b(6|six)\b")

# ---- products_using (6)
q("products_using", "We're sending the torque drivers out for calibration. Which of our products use a torque driver somewhere in their process?",
  pattern=prods("PGH8", "LBC3", "BLC7"), none=others("PGH8", "LBC3", "BLC7"))
q("products_using", "The circlip pliers broke. Maintenance wants to know which products are affected.",
  pattern=prods("LBC3", "BLC7", "PBS6"), none=others("LBC3", "BLC7", "PBS6"))
q("products_using", "If the grease gun is out of service, which products can't be built?",
  pattern=prods("PGH8", "PBS6"), none=others("PGH8", "PBS6"))
q("products_using", "Purchasing says the M4 screws p14827 are on backorder. They asked which products use them.",
  pattern=prods("PGH8", "LBC3", "BLC7"), none=others("PGH8", "LBC3", "BLC7"))
q("products_using", "Quality has a suspect lot of output bearings, part p14822. Which products is that part built into?",
  pattern=prods("PGH8", "PBS6"), none=others("PGH8", "PBS6"))
q("products_using", "A technician asks which assemblies need a spring hook at some point.",
  pattern=prods("LBC3", "BLC7"), none=others("LBC3", "BLC7"))

# ---- loose_step (6)
q("loose_step", "On the PGH8, the bit where the toothed ring gets pushed down into the housing — what tool does he use for that?",
  all=["arbor press"])
q("loose_step", "LBC3: she means the step where the little spring is dropped into its pocket. Which operation is that called?",
  all=["Insert detent spring"])
q("loose_step", "On BLC7 there's a step where the spring that pulls the lever back gets attached. He wants to know what tool is used there.",
  all=["spring hook"])
q("loose_step", "PBS6: at the end they spin the shaft to check it's free. What do they spin it on?",
  all=["test mandrel"])
q("loose_step", "On the lever bowl clamp, the operation where the pin is pushed through the lever and clipped at both ends — which parts go in at that point?",
  ids=["p14832", "p14833"])
q("loose_step", "PGH8: how long should it take to put the lid on and screw it down?",
  pattern=r"\b50\b")

# ---- part_ref (5)
q("part_ref", "Caller read part number p14824 off a bag and asks what it is and what it's used for.",
  all=["planet gear"])
q("part_ref", "How many of p14827 does the PGH8 top cover take? He wants to be sure he has enough.",
  pattern=r"\b(4|four)\b")
q("part_ref", "What is p14838? It turned up on a pick list for the lift clamp.",
  all=["return spring"])
q("part_ref", "On LBC3, how many p14829 are fitted per clamp?",
  pattern=r"\b(2|two)\b")
q("part_ref", "A technician found a box labelled p14839 and wants to know what that part is.",
  all=["beater shaft"])

# ---- refuse (8): the documents do not say
q("refuse", "Industrial engineering wants the total cycle time for the bowl lift clamp BLC7. What is it?", refuse=True)
q("refuse", "On BLC7, how many seconds is the bowl pin pressing step supposed to take?", refuse=True)
q("refuse", "The tech on PGH8 asks what torque the top cover screws should be tightened to.", refuse=True)
q("refuse", "He'd like to know which NLGI grade the gear grease on the PGH8 line is.", refuse=True)
q("refuse", "For the LBC3 clamp force test, what minimum holding force counts as a pass?", refuse=True)
q("refuse", "Purchasing asks who supplies the circlips used on the bowl clamps.", refuse=True)
q("refuse", "What is the maximum allowed backlash on the PGH8 gear head? The operator can't find the limit.", refuse=True)
q("refuse", "Sales is asking what gear ratio the PGH8 planetary gear head has.", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
