"""Write questions.jsonl of the blind688 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last
q("first_last", "um whats the very first thing you do on mlh27", all=["Place hook body"])
q("first_last", "ok so how does tdc52 finish like what is the last op on it", all=["Runout test"])
q("first_last", "lhc46 where do we start on that one", all=["Clamp carrier frame"])
q("first_last", "and the coupler shaft tcs19 what's the final step", all=["Spin test"])
q("first_last", "what do we wrap up the latch hook mlh27 with at the end", all=["Apply batch label"])
q("first_last", "first operation for the turntable drive coupler please", all=["Load coupler hub"])

# product_tools
q("product_tools", "what tools do i need to get ready for mlh27 like all of them",
  all=["hook nest", "arbor press", "spring hook", "pad applicator", "torque driver", "no-go", "label printer"])
q("product_tools", "um which tools are used on the turntable drive coupler tdc52",
  all=["press nest", "arbor press", "O-ring cone", "clip pliers", "torque driver", "runout gauge"])
q("product_tools", "give me the tool list for lhc46 the latch hook carrier",
  all=["assembly fixture", "hook gripper", "spring hook", "pad applicator", "no-go"])
q("product_tools", "so for tcs19 what tooling has to be at the station",
  all=["vee block", "arbor press", "O-ring cone", "hand press", "runout gauge"])
q("product_tools", "does mlh27 need a torque driver anywhere", yes=True)

# product_parts
q("product_parts", "what parts go into mlh27 all the part numbers",
  ids=["p16820", "p16821", "p16822", "p16823", "p16824", "p16825", "p16826"])
q("product_parts", "uh list me every part for tdc52",
  ids=["p16827", "p16828", "p16829", "p16830", "p16831", "p16832", "p16825"])
q("product_parts", "which components do we need to kit for the door latch hook carrier",
  ids=["p16833", "p16834", "p16835", "p16836", "p16823"])
q("product_parts", "like what's the bill of parts on tcs19",
  ids=["p16837", "p16838", "p16829", "p16830", "p16839"])

# before_after
q("before_after", "on mlh27 what has to be done right before the bracket gets mounted",
  all=["Hook torsion spring", "Fit damper pad"], none=["Gauge hook travel", "Apply batch label"])
q("before_after", "after the damper pad goes on mlh27 whats next",
  all=["Mount bracket"], none=["Insert pivot pin", "Place hook body", "Hook torsion spring"])
q("before_after", "on tdc52 can i fit the o ring before the drive pins are in", yes=True)
q("before_after", "what needs finishing before op fifty the retaining clip on tdc52",
  all=["Fit O-ring", "Insert drive pins"], none=["Screw spacer washer", "Runout test"])
q("before_after", "lhc46 um everything that has to happen before you can hang the extension spring",
  all=["Clamp carrier frame", "Insert upper hook", "Insert lower hook"],
  none=["Fit damper pads", "Check latch engagement"])
q("before_after", "what comes after the damper pads on the latch hook carrier",
  all=["Check latch engagement"], none=["Hang extension spring", "Insert upper hook"])
q("before_after", "tcs19 once the o ring is on what step do i do next",
  all=["Insert cross pin"], none=["Fit drive dog", "Press bushing", "Spin test"])

# times
q("times", "how long is step six on mlh27", pattern=r"\b90\b|1\.5 min")
q("times", "whats the total time to build one mlh27", pattern=r"\b290\b|4 min(utes)?,? (and )?50")
q("times", "on tdc52 how long does pressing the drive pins take", pattern=r"\b45\b")
q("times", "um add up all the op times for tdc52 for me", pattern=r"\b230\b|3 min(utes)?,? (and )?50")
q("times", "the spin test on tcs19 how many minutes is that", pattern=r"\b120\b|\b2 min|two min")
q("times", "total assembly time tcs19", pattern=r"\b375\b|6 min(utes)?,? (and )?15|6\.25 min")
q("times", "how long is step four on the coupler shaft", pattern=r"\b45\b|0\.75 min")

# counts
q("counts", "how many steps are there on mlh27", pattern=r"\b(7|seven)\b")
q("counts", "how many different part numbers does tdc52 have", pattern=r"\b(7|seven)\b")
q("counts", "like how many different tools does lhc46 use", pattern=r"\b(5|five)\b")
q("counts", "number of steps for tcs19", pattern=r"\b(6|six)\b")
q("counts", "how many damper pads go on one lhc46", pattern=r"\b(2|two)\b")
q("counts", "uh how many distinct tools for the coupler shaft tcs19", pattern=r"\b(5|five)\b")

# products_using
q("products_using", "which products use the arbor press",
  all=["MLH27", "TDC52", "TCS19"], none=["LHC46"])
q("products_using", "what products is p16825 used in", all=["MLH27", "TDC52"], none=["LHC46", "TCS19"])
q("products_using", "um where else do we use the spring hook which products",
  all=["MLH27", "LHC46"], none=["TDC52", "TCS19"])
q("products_using", "p16829 the o ring which products need it", all=["TDC52", "TCS19"], none=["MLH27", "LHC46"])
q("products_using", "which of our products get a runout gauge check", all=["TDC52", "TCS19"], none=["MLH27", "LHC46"])
q("products_using", "is the torque driver used on more than one product which ones",
  all=["MLH27", "TDC52"], none=["LHC46", "TCS19"])

# loose_step
q("loose_step", "on mlh27 what do they use for sticking the rubber thing on the nose of the hook",
  all=["pad applicator"])
q("loose_step", "what tool for the bit where the clip gets snapped on the hub neck on tdc52", all=["clip pliers"])
q("loose_step", "lhc46 the step where you check both hooks actually catch what do i need for it", all=["no-go"])
q("loose_step", "when you push the dog thing over the pin on tcs19 till it clicks how long does that take",
  pattern=r"\b90\b|1\.5 min")
q("loose_step", "the bit where the pin goes through the hook eye on mlh27 whats the part number", ids=["p16821"])
q("loose_step", "tdc52 the one where the steel insert gets pressed into the bore how long is it",
  pattern=r"\b30(\.0)? ?(s\b|sec)")

# part_ref
q("part_ref", "what is p16838 for", all=["bushing"])
q("part_ref", "how many of p16830 go into one tdc52", pattern=r"\b(3|three)\b")
q("part_ref", "p16823 what is that part", all=["damper pad"])
q("part_ref", "which step uses p16831", all=["Mount retaining clip"])
q("part_ref", "how many p16825 screws on mlh27", pattern=r"\b(2|two)\b")

# refuse
q("refuse", "how long does it take to hang the extension spring on lhc46", refuse=True)
q("refuse", "whats the total build time for the latch hook carrier", refuse=True)
q("refuse", "what torque do i set for the bracket screws on mlh27", refuse=True)
q("refuse", "um whats the cycle time target for the tdc52 line", refuse=True)
q("refuse", "who supplies the o rings for tcs19", refuse=True)
q("refuse", "what colour is the batch label on mlh27", refuse=True)
q("refuse", "how many tdc52 do we build per shift", refuse=True)
q("refuse", "what press force does the sintered bushing need on tcs19", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
