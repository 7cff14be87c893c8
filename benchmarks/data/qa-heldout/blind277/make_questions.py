"""Write questions.jsonl of the blind277 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "What's the opening operation on HGB5?", all=["Load bushing body"])
q("first_last", "Which step closes out the MRF2 recliner fitting?", all=["Release torque check"])
q("first_last", "What does the RRH6 handle routing start with?", all=["Load handle shell"])
q("first_last", "Last thing done to an HGT9 tube before it leaves the station?", all=["Height check"])
q("first_last", "For MRF2 and HGB5, tell me the first operation of each.", all=["Place fixed plate", "Load bushing body"])
q("first_last", "final op on the RRH6 release handle?", all=["Function check"])

# product_tools
q("product_tools", "List every tool the HGB5 bushing line needs.",
  all=["holding fixture", "spring hook", "arbor press", "collar tool", "snap fixture", "grease dispenser", "push-pull gauge"])
q("product_tools", "Which tools do I have to provide at the station to build MRF2?",
  all=["assembly fixture", "pawl gripper", "arbor press", "spring hook", "laser welder", "torque wrench"])
q("product_tools", "What equipment is used across the whole RRH6 routing?",
  all=["handle nest", "arbor press", "spring hook", "cable crimper", "torque driver", "push-pull gauge"])
q("product_tools", "Give me the complete tool list for the HGT9 guide tube.",
  all=["tube clamp", "arbor press", "liner mandrel", "collar tool", "torque driver", "height gauge"])
q("product_tools", "Does the MRF2 recliner fitting need a torque driver at any step?", yes=False)

# product_parts
q("product_parts", "Which part numbers make up an HGB5?", ids=["p9060", "p9061", "p9062", "p9063", "p9064"])
q("product_parts", "Give the full bill of parts for the MRF2 fitting.",
  ids=["p9066", "p9067", "p9068", "p9069", "p9070", "p9071"])
q("product_parts", "What components go into the RRH6 release handle, by part number?",
  ids=["p9072", "p9073", "p9074", "p9075", "p9076", "p9065"])
q("product_parts", "I need every part ID consumed when assembling HGT9.",
  ids=["p9077", "p9078", "p9079", "p9063", "p9065"])

# before_after
q("before_after", "Which operations feed directly into clipping the trim bezel on HGB5?",
  all=["Press detent button", "Fit sealing collar"], none=["Grease bore", "Detent force test"])
q("before_after", "On MRF2, what can start right after the fixed plate has been placed?",
  all=["Insert locking pawls", "Fit cam"], none=["Weld retaining ring", "Release torque check"])
q("before_after", "Everything that has to be complete, directly or indirectly, before the spiral spring is hooked on MRF2?",
  all=["Place fixed plate", "Insert locking pawls", "Fit cam"],
  none=["Join moving plate", "Weld retaining ring", "Release torque check"])
q("before_after", "Does fitting the sealing collar on HGB5 depend on the locking spring already being in?", yes=False)
q("before_after", "RRH6: what is the next operation after the Bowden cable is attached?",
  all=["Screw handle cover"], none=["Fit return spring", "Load handle shell", "Insert pivot pin"])
q("before_after", "On HGT9, which steps must all be done before the flange screws can be tightened?",
  all=["Clamp guide tube", "Press end cap", "Insert sliding liner", "Fit sealing collar"], none=["Height check"])
q("before_after", "Once the trim bezel is clipped on an HGB5, which operations are still left to do?",
  all=["Grease bore", "Detent force test"],
  none=["Insert locking spring", "Fit sealing collar", "Press detent button", "Load bushing body"])

# times (seconds as stored)
q("times", "How long is step 5 on HGB5?", pattern=r"\b60\b|\b1(\.0)?\s*min")
q("times", "What's the total work content of an HGB5, all steps added up?", pattern=r"\b280\b|4\s*min\w*\s*(and\s*)?40")
q("times", "How much time is allowed for the detent force test on the HGB5?", pattern=r"\b90\b|\b1\.5\s*min")
q("times", "How long does the height check take on HGT9?", pattern=r"\b120\b|\b2(\.0)?\s*min")
q("times", "Sum of all step times for HGT9?", pattern=r"\b290\b|4\s*min\w*\s*(and\s*)?50")
q("times", "On RRH6, how many seconds does crimping the cable take?", pattern=r"\b45\b")
q("times", "Total cycle time for one RRH6 release handle?", pattern=r"\b220\b|3\s*min\w*\s*(and\s*)?40")

# counts
q("counts", "How many steps are in the HGB5 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Number of operations on RRH6?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different part numbers does MRF2 use?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct tools are needed for HGT9?", pattern=r"\b6\b|\bsix\b")
q("counts", "Count the different tools on the MRF2 instruction for me.", pattern=r"\b6\b|\bsix\b")
q("counts", "How many steps does the MRF2 assembly have?", pattern=r"\b7\b|\bseven\b")

# products_using
q("products_using", "Which of our products use a spring hook?", all=["HGB5", "MRF2", "RRH6"], none=["HGT9"])
q("products_using", "Where is the torque driver used - which products?", all=["RRH6", "HGT9"], none=["HGB5", "MRF2"])
q("products_using", "Which products get checked with the push-pull gauge?", all=["HGB5", "RRH6"], none=["HGT9", "MRF2"])
q("products_using", "Which products consume part p9065?", all=["RRH6", "HGT9"], none=["HGB5", "MRF2"])
q("products_using", "The sealing collar p9063 - which products is it built into?", all=["HGB5", "HGT9"], none=["MRF2", "RRH6"])
q("products_using", "Which products need the arbor press somewhere in their routing?", all=["HGB5", "MRF2", "RRH6", "HGT9"])

# loose_step
q("loose_step", "On HGB5, which step puts lubricant inside the bushing?", pattern=r"Grease bore|step\s*6\b")
q("loose_step", "MRF2: the bit where the ring gets laser welded on - which step is that?", pattern=r"Weld retaining ring|step\s*6\b")
q("loose_step", "Where in the RRH6 routing does the cable get crimped?", pattern=r"Attach Bowden cable|op\s*40\b")
q("loose_step", "HGT9: when the plastic liner is pushed into the tube, what tool is that done with?", all=["liner mandrel"])
q("loose_step", "What do operators use to put the pawls into the MRF2 plate?", all=["pawl gripper"])
q("loose_step", "On RRH6, the step where the lid gets screwed down - how long does it take?", pattern=r"\b40\s*(s\b|sec)")

# part_ref
q("part_ref", "What is p9067 for?", all=["locking pawl", "MRF2"])
q("part_ref", "How many of p9065 does one RRH6 need?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "Which step on HGT9 consumes p9079?", all=["Insert sliding liner"])
q("part_ref", "p9071 - what is it, and in which MRF2 operation does it go on?", all=["retaining ring", "Join moving plate"])
q("part_ref", "What's part p9074?", all=["return spring"])

# refuse (no part ID)
q("refuse", "What torque are the M4 screws on the RRH6 cover tightened to?", refuse=True)
q("refuse", "How long does the laser weld take on MRF2?", refuse=True)
q("refuse", "What is the total cycle time of the MRF2 recliner fitting?", refuse=True)
q("refuse", "Who supplies the Bowden cable for RRH6?", refuse=True)
q("refuse", "Which grease grade is specified for the HGB5 bore?", refuse=True)
q("refuse", "What is the pass limit for the detent release force on HGB5?", refuse=True)
q("refuse", "What material is the HGT9 end cap made of?", refuse=True)
q("refuse", "How many RRH6 handles are built per shift?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for row in Q:
            f.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), Counter(r["category"] for r in Q))
