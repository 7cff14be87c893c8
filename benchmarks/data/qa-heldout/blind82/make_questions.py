"""Write questions.jsonl of the blind82 held-out set (run from this folder). Expectations follow docs/."""

import json
from pathlib import Path

Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last
q("first_last", "burner gbn5 - whats the very first op?", all=["Mount burner base"])
q("first_last", "gbn5 last thing done before it leaves the station", all=["Leak test"])
q("first_last", "rvh8 valve head: wat do we start with", all=["Place head housing"])
q("first_last", "radiator head RVH8, final step?", all=["Stroke check"])
q("first_last", "hpf6 fan unit - opening operation", all=["Mount fan bracket"])
q("first_last", "fan unit hpf6: what closes out the job", all=["Vibration test"])
# product_tools
q("product_tools", "burner GBN5: list every tool needed",
  all=["burner fixture", "torque wrench", "torque driver", "tube press", "leak tester"])
q("product_tools", "tools for rvh8 thermostat head?",
  all=["head fixture", "spring pliers", "seal press", "torque driver", "snap fixture", "stroke gauge"])
q("product_tools", "heat pump fan hpf6 - what tooling do i need at the cell",
  all=["assembly fixture", "torque driver", "hub press", "balancing machine", "snap fixture",
       "cable tie gun", "vibration meter"])
q("product_tools", "does gbn5 need a torque wrench?", yes=True)
q("product_tools", "rvh8 - any tube press used on it?", yes=False)
# product_parts
q("product_parts", "gbn5 burner bom, part numbers pls",
  ids=["p7501", "p7502", "p7503", "p7504", "p7505", "p7506", "p7507", "p7510", "p7511"])
q("product_parts", "which parts make up the radiator valve head rvh8",
  ids=["p7520", "p7521", "p7522", "p7523", "p7524", "p7525", "p7526"])
q("product_parts", "hpf6 fan unit: all parts",
  ids=["p7540", "p7541", "p7542", "p7543", "p7544", "p7545", "p7546", "p7510"])
q("product_parts", "burner: parts going in at the manifold sealing step?", ids=["p7506", "p7507", "p7511"])
# before_after
q("before_after", "gbn5: what has to be finished directly before seal gas manifold can start",
  all=["Press burner tube", "Fit flame sensor"], none=["Leak test"])
q("before_after", "gbn5 can i fit the flame sensor before the ignition electrode is in?", yes=False)
q("before_after", "burner leak test - everything that must be done before it",
  all=["Mount burner base", "Fit gas nozzle", "Install ignition electrode", "Press burner tube",
       "Fit flame sensor", "Seal gas manifold"])
q("before_after", "rvh8 what comes immediatly before screwing on the adapter nut",
  all=["Fit return spring", "Press in O-rings"], none=["Stroke check", "Snap on setting knob"])
q("before_after", "valve head: does pressing the o-rings depend on the wax sensor going in first?", yes=False)
q("before_after", "rvh8, which steps follow directly after place head housing",
  all=["Insert wax sensor", "Press in O-rings"], none=["Fit return spring", "Screw on adapter nut"])
q("before_after", "fan unit hpf6: what comes right after press impeller", all=["Balance impeller"],
  none=["Vibration test"])
# times
q("times", "gbn5 step 6 how long", pattern=r"\b120\b|\b2 ?min")
q("times", "burner total cycle time?", pattern=r"\b525\b")
q("times", "leak test time on the burner", pattern=r"\b180\b|\b3 ?min")
q("times", "rvh8 time for the o-ring pressing", pattern=r"\b30\b")
q("times", "valve head rvh8 - total time all steps", pattern=r"\b225\b")
q("times", "rvh8 step 3 secs?", pattern=r"\b25\b")
q("times", "gbn5 how long does fitting the electrode take", pattern=r"\b60\b|\b1 ?min")
# counts
q("counts", "how many steps gbn5", pattern=r"\b7\b")
q("counts", "number of diffrent tools on hpf6", pattern=r"\b7\b")
q("counts", "how many M5 screws go in the burner", pattern=r"\b4\b")
q("counts", "rvh8 how many distinct parts", pattern=r"\b7\b")
q("counts", "gbn5 - how many different tools", pattern=r"\b5\b")
q("counts", "hpf6 cable ties qty", pattern=r"\b3\b")
# products_using
q("products_using", "which products use a torque driver", all=["GBN5", "RVH8", "HPF6"])
q("products_using", "snap fixture - used on which products?", all=["RVH8", "HPF6"], none=["GBN5"])
q("products_using", "who uses the M4 screws", all=["GBN5", "HPF6"], none=["RVH8"])
q("products_using", "which product needs the leak tester", all=["GBN5"], none=["RVH8", "HPF6"])
q("products_using", "what products have o-rings in them", all=["RVH8"], none=["GBN5", "HPF6"])
q("products_using", "balancing machine, which units", all=["HPF6"], none=["GBN5", "RVH8"])
# loose_step
q("loose_step", "burner: the bit where the perforated tube gets pushed on, which op is that", all=["Press burner tube"])
q("loose_step", "rvh8 the step where the spring goes over the pin", all=["Fit return spring"])
q("loose_step", "valve head, clipping the knob on - what tool", all=["snap fixture"])
q("loose_step", "fan unit: where they add the balance weights, tool?", all=["balancing machine"])
q("loose_step", "hpf6 which step ties the cable down", all=["Route motor cable"])
q("loose_step", "gbn5 when the gas side gets pressurised what do we use", all=["leak tester"])
# part_ref
q("part_ref", "what is p7505", all=["flame sensor"])
q("part_ref", "p7523 how many per valve head", pattern=r"\b2\b")
q("part_ref", "p7543 - which step uses it", all=["Balance impeller"])
q("part_ref", "what product is p7524 in", all=["RVH8"])
q("part_ref", "how many p7511 on gbn5", pattern=r"\b4\b")
# refuse
q("refuse", "hpf6 how long does the impeller pressing take", refuse=True)
q("refuse", "fan unit total cycle time?", refuse=True)
q("refuse", "gbn5 what torque for the M5 screws", refuse=True)
q("refuse", "rvh8 who supplies the wax sensor", refuse=True)
q("refuse", "whats the unit cost of the burner", refuse=True)
q("refuse", "which shift builds the valve heads", refuse=True)
q("refuse", "hpf6 what rpm is the rated speed for the vib test", refuse=True)
q("refuse", "gbn5 leak test: max allowed pressure drop?", refuse=True)

Path(__file__).resolve().parent.joinpath("questions.jsonl").write_text(
    "".join(json.dumps(x) + "\n" for x in Q), encoding="utf-8")
