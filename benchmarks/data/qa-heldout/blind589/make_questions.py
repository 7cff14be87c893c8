"""Write questions.jsonl of the blind589 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
import re
from pathlib import Path

HERE = Path(__file__).resolve().parent

KIND = {
    "HCT8": "cam chain tensioner",
    "SPC3": "rear sprocket carrier",
    "RCT6": "roller chain tensioner",
    "QSC7": "quick-release sprocket carrier",
}

QUESTIONS: list[dict] = []


def q(category: str, question: str, **expect) -> None:
    QUESTIONS.append({"category": category, "question": question, "expect": expect})


def products(*ids: str) -> dict:
    """Every product named (by ID or kind, whole word), the others not."""
    pattern = "(?s)" + "".join(rf"(?=.*(?:\b{i}\b|{re.escape(KIND[i])}))" for i in ids)
    others = [i for i in KIND if i not in ids]
    return {"pattern": pattern, "none": others + [KIND[i] for i in others]}


# first_last (6)
q("first_last", "Which operation starts off the HCT8 tensioner?", all=["Clamp tensioner body"])
q("first_last", "what's the very last thing we do on the HCT8 before it leaves the bench", all=["Leak-down test"])
q("first_last", "On the rear sprocket carrier SPC3, which op comes first?", all=["Load carrier hub"])
q("first_last", "RCT6 - what's the closing operation?", all=["Function check"])
q("first_last", "First job when building a QSC7?", all=["Seat carrier"])
q("first_last", "Which step finishes off the quick-release sprocket carrier?", all=["Spin check"])

# product_tools (5)
q("product_tools", "Which tools do I need at the line for the HCT8?",
  all=["body fixture", "arbor press", "spring guide", "gasket locator", "circlip pliers", "oil dispenser",
       "leak-down tester"])
q("product_tools", "List all the tooling used to put together the rear sprocket carrier.",
  all=["press table", "arbor press", "circlip pliers", "rubber mallet", "sleeve drift", "sprocket locator",
       "torque wrench", "seal driver", "dial indicator"])
q("product_tools", "what tools does the RCT6 instruction call for?",
  all=["arm fixture", "arbor press", "torque wrench", "spring hook", "circlip pliers", "spring scale"])
q("product_tools", "Give me every tool the quick-release sprocket carrier needs.",
  all=["carrier fixture", "bearing press", "circlip pliers", "grease brush", "torque wrench", "feeler gauge",
       "dial indicator"])
q("product_tools", "Does the QSC7 need an arbor press anywhere?", yes=False)

# product_parts (4)
q("product_parts", "Which parts go into the HCT8? I need the part numbers.",
  ids=["p15160", "p15161", "p15162", "p15163", "p15165", "p15167"])
q("product_parts", "bill of materials for SPC3 please",
  ids=["p15168", "p15169", "p15170", "p15171", "p15172", "p15173", "p15174", "p15175"])
q("product_parts", "What parts does the roller chain tensioner use?",
  ids=["p15176", "p15177", "p15178", "p15179", "p15164", "p15165"])
q("product_parts", "Part numbers needed to kit one QSC7?", ids=["p15166", "p15169", "p15170", "p15172"])

# before_after (7)
q("before_after", "On the HCT8, which steps does setting the retaining clip wait on directly?",
  all=["Insert plunger", "Fit mounting gasket"], none=["Press check valve", "Insert plunger spring", "Bleed oil chamber"])
q("before_after", "Everything that has to be finished on HCT8 before the oil chamber gets bled?",
  all=["Clamp tensioner body", "Press check valve", "Insert plunger spring", "Insert plunger", "Fit mounting gasket",
       "Set retaining clip"], none=["Leak-down test"])
q("before_after", "For SPC3, which ops feed straight into op 60?",
  all=["Insert cush rubbers", "Fit spacer sleeve"], none=["Torque sprocket nuts", "Fit dust seal", "Runout check"])
q("before_after", "On the SPC3 sheet, what all has to be done before the spacer sleeve can go in?",
  all=["Load carrier hub", "Press carrier bearing", "Fit bearing circlip"],
  none=["Insert cush rubbers", "Mount rear sprocket", "Torque sprocket nuts"])
q("before_after", "Does inserting the cush rubbers on SPC3 have to wait for the carrier bearing to be pressed?",
  yes=False)
q("before_after", "Once the RCT6 tensioner arm is clamped, which steps can start right away?",
  all=["Press pivot bushing", "Fit chain roller"], none=["Hook tension spring", "Function check"])
q("before_after", "on QSC7 what comes straight after greasing the splines?",
  all=["Tighten sprocket nuts"], none=["Adjust release cam", "Spin check", "Fit circlip"])

# times (7)
q("times", "How long is step 7 on HCT8?", pattern=r"\b90\b|1\.5 min")
q("times", "What's the total assembly time for one HCT8?", pattern=r"\b385\b")
q("times", "If I put steps 2 and 3 of the HCT8 on one station, how much work is that?", pattern=r"\b60\b|\b1 min")
q("times", "work content of op 70 on the SPC3?", pattern=r"\b80\b")
q("times", "Sum of all the SPC3 operation times?", pattern=r"\b375\b|6\.25 min|6 min 15")
q("times", "How much time does pressing the bearings into the QSC7 take?", pattern=r"\b90\b|1\.5 min")
q("times", "Adding up every step of the quick-release sprocket carrier, what total do we get?",
  pattern=r"\b390\b|6\.5 min|6 min 30")

# counts (6)
q("counts", "How many steps are on the SPC3 routing sheet?", pattern=r"\b9\b|\bnine\b")
q("counts", "How many operations does the RCT6 have?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools are used on the HCT8?", pattern=r"\b7\b|\bseven\b")
q("counts", "how many distinct part numbers go into a QSC7", pattern=r"\b4\b|\bfour\b")
q("counts", "How many cush drive rubbers does one SPC3 take?", pattern=r"\b6\b|\bsix\b")
q("counts", "Number of steps for the hydraulic cam chain tensioner?", pattern=r"\b8\b|\beight\b")

# products_using (6)
q("products_using", "Which products need the arbor press?", **products("HCT8", "SPC3", "RCT6"))
q("products_using", "Where is the torque wrench used - which products?", **products("SPC3", "RCT6", "QSC7"))
q("products_using", "Which assemblies get checked with the dial indicator?", **products("SPC3", "QSC7"))
q("products_using", "What products use circlip pliers?", **products("HCT8", "SPC3", "RCT6", "QSC7"))
q("products_using", "Which products is the retaining clip p15165 fitted to?", **products("HCT8", "RCT6"))
q("products_using", "the sprocket nuts p15172 - which products take them?", **products("SPC3", "QSC7"))

# loose_step (6)
q("loose_step", "On HCT8, which step is the one where the oil is filled in and the air worked out?",
  all=["Bleed oil chamber"])
q("loose_step", "For SPC3, what tool do we use when pushing the rubber dampers into the hub?", all=["rubber mallet"])
q("loose_step", "how long does the bit where the dust seal gets driven into the SPC3 hub take?", pattern=r"\b30\b")
q("loose_step", "On RCT6, what tool is used for hooking the spring on?", all=["spring hook"])
q("loose_step", "On the QSC7, what's the step where the cam gap gets set called, and how long is it?",
  all=["Adjust release cam"], pattern=r"\b45\b")
q("loose_step", "Which part goes in on the HCT8 when the spring is dropped into the bore?", ids=["p15162"])

# part_ref (5)
q("part_ref", "What is p15174 for?", all=["sprocket"], pattern=r"\bSPC3\b|rear sprocket carrier")
q("part_ref", "How many p15169 go into one QSC7?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "how many of p15172 does the SPC3 need", pattern=r"\b6\b|\bsix\b")
q("part_ref", "Which step of the RCT6 uses p15179?", all=["Fit chain roller"])
q("part_ref", "What's p15161?", all=["check valve"])

# refuse (8): the documents cannot answer; no part ID in the question
q("refuse", "How long does the function check on the RCT6 take?", refuse=True)
q("refuse", "What's the total cycle time for the roller chain tensioner?", refuse=True)
q("refuse", "Who supplies the plunger spring for the HCT8?", refuse=True)
q("refuse", "Which grease grade goes on the QSC7 splines?", refuse=True)
q("refuse", "How many operators does the SPC3 line need?", refuse=True)
q("refuse", "What oil viscosity is used to bleed the HCT8?", refuse=True)
q("refuse", "What's the first operation on the front sprocket carrier FSC2?", refuse=True)
q("refuse", "How much does the RCT6 tensioner arm cost?", refuse=True)


if __name__ == "__main__":
    for item in QUESTIONS:
        if "pattern" in item["expect"]:
            re.compile(item["expect"]["pattern"])
        if item["category"] == "refuse":
            assert not re.search(r"\bp\d+\b", item["question"], re.I), item
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in QUESTIONS:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    counts: dict[str, int] = {}
    for item in QUESTIONS:
        counts[item["category"]] = counts.get(item["category"], 0) + 1
    print(len(QUESTIONS), counts)
