"""Write questions.jsonl of the blind185 held-out set (run from this folder)."""
import json
from pathlib import Path

W, K, C = r"\bWNP8\b", r"\bKRB3\b", r"\bCPH9\b"
Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last 6
q("first_last", "On the winch post WNP8, the assembly is begun with which operation?", all=["Mount post tube"])
q("first_last", "the last operation carried out on the keel roller bracket KRB3 is what", all=["Spin check"])
q("first_last", "For CPH9, which step is performed first?", all=["Clamp coupling housing"])
q("first_last", "Completion of the coupling head CPH9 is marked by which operation?", all=["Latch test"])
q("first_last", "KRB3: the opening operation of the routing is which one?", all=["Clamp bracket arm"])
q("first_last", "By which operation is the WNP8 winch post finished off?", all=["Final inspection"])

# product_tools 5
q("product_tools", "For the assembly of WNP8, which tools are required?",
  all=["post fixture", "arbor press", "torque wrench", "rubber mallet", "marker pen"])
q("product_tools", "the tooling needed over the whole KRB3 keel roller bracket routing, list it please",
  all=["post fixture", "arbor press", "rubber mallet", "torque wrench", "circlip pliers", "grease gun", "feeler gauge"])
q("product_tools", "Which equipment is called for by the coupling head CPH9 steps?",
  all=["coupling jig", "spring compressor", "rubber mallet", "torque wrench", "shackle key", "grease gun", "test ball"])
q("product_tools", "what tools have to be provided at the station for building the winch post",
  all=["post fixture", "arbor press", "torque wrench", "rubber mallet", "marker pen"])
q("product_tools", "The provision of which tools is needed for the coupling head assembly?",
  all=["coupling jig", "spring compressor", "rubber mallet", "torque wrench", "shackle key", "grease gun", "test ball"])

# product_parts 4
q("product_parts", "Which parts are consumed in the build of WNP8?",
  ids=["p6680", "p6681", "p6682", "p6683", "p6684", "p6685", "p6686", "p6690"])
q("product_parts", "the bill of parts for the keel roller bracket KRB3 consists of which items",
  ids=["p6686", "p6687", "p6688", "p6689", "p6690", "p6691", "p6692", "p6693", "p6694"])
q("product_parts", "For CPH9, the part numbers used throughout the assembly are which?",
  ids=["p6686", "p6690", "p6695", "p6696", "p6697", "p6698", "p6699"])
q("product_parts", "all components that go into the coupling head, by part number",
  ids=["p6686", "p6690", "p6695", "p6696", "p6697", "p6698", "p6699"])

# before_after 7
q("before_after", "On WNP8, the pressing of the bow stop bushing is followed by which operation?",
  all=["Attach bow roller"], none=["Final inspection", "Mount post tube"])
q("before_after", "Before the tightening of the U-bolts on the winch post can be started, which operations have to be completed?",
  all=["Fit winch plate", "Attach bow roller"], none=["Final inspection"])
q("before_after", "KRB3: the greasing of the roller is directly preceded by which steps?",
  all=["Fit pivot plate", "Insert circlips"], none=["Spin check"])
q("before_after", "In KRB3, the fitting of the pivot plate has to wait for the completion of which step?",
  all=["Clamp bracket arm"], none=["Press roller bearings", "Mount roller spindle", "Spin check"])
q("before_after", "which operations must all be done, directly or indirectly, before the circlips are inserted on KRB3",
  all=["Clamp bracket arm", "Press roller bearings", "Mount roller spindle"], none=["Fit pivot plate", "Grease roller", "Spin check"])
q("before_after", "On the coupling head, the fitting of the latch lever is followed by which operation?",
  all=["Mount coupling"], none=["Clamp coupling housing", "Latch test"])
q("before_after", "For the winch post, once the post tube is mounted, the next operations that can be begun are which?",
  all=["Press bow stop bushing", "Fit winch plate"], none=["Final inspection", "Tighten U-bolts"])

# times 7
q("times", "the duration of step 4 on KRB3 is how long", pattern=r"\b120\b|\b2 min")
q("times", "How much time is taken up by the greasing of the keel roller bracket's roller?", pattern=r"\b90\b|\b1\.5 min")
q("times", "The total assembly time of the coupling head CPH9 amounts to what?", pattern=r"\b315\b")
q("times", "Summed over all operations, how long does the KRB3 routing take", pattern=r"\b390\b|\b6\.5 min")
q("times", "On CPH9, the mounting of the coupling onto the drawbar is allowed how many seconds?", pattern=r"\b90\b")
q("times", "the time allotted to step 5 of cph9 is given as what?", pattern=r"\b50\b")
q("times", "How long is the spin check on the keel roller bracket given in the routing?", pattern=r"\b25\b")

# counts 6
q("counts", "WNP8 is made up of how many operations?", pattern=r"\b6\b|\bsix\b")
q("counts", "the number of steps in the keel roller bracket routing is what", pattern=r"\b7\b|\bseven\b")
q("counts", "How many distinct tools are called for across the KRB3 steps?", pattern=r"\b7\b|\bseven\b")
q("counts", "For the coupling head CPH9, how many different part numbers are used?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many M10 hex bolts are required by the winch post assembly?", pattern=r"\b4\b|\bfour\b")
q("counts", "By how many different tools is the WNP8 assembly served?", pattern=r"\b5\b|\bfive\b")

# products_using 6
q("products_using", "In which products is the torque wrench used?", all=["WNP8", "KRB3", "CPH9"])
q("products_using", "the arbor press is needed by which products", all=["WNP8", "KRB3"], none=["CPH9"])
q("products_using", "Which assemblies call for the grease gun?", all=["KRB3", "CPH9"], none=["WNP8"])
q("products_using", "Where is the post fixture employed, in which products?", all=["WNP8", "KRB3"], none=["CPH9"])
q("products_using", "The nyloc nuts are fitted in which products?", all=["WNP8", "KRB3", "CPH9"])
q("products_using", "which of our products have the rubber mallet in their steps", all=["WNP8", "KRB3", "CPH9"])

# loose_step 6
q("loose_step", "On the winch post, the bit where the roller gets slid onto its axle is done with which tool?",
  all=["rubber mallet"])
q("loose_step", "KRB3, the operation where the bearings are pushed into the roller hub: which tool is used?",
  all=["arbor press"])
q("loose_step", "For the coupling head, the putting on of the safety chain takes how long?", pattern=r"\b50\b")
q("loose_step", "On CPH9 the spring going in behind the ball cup is performed with which tool?",
  all=["spring compressor"])
q("loose_step", "what parts are needed where the circlips are snapped onto the spindle ends on the keel roller bracket",
  ids=["p6693"])
q("loose_step", "The step on the winch post where the plate for the winch is put on top, which parts are used there?",
  ids=["p6682", "p6690"])

# part_ref 5
q("part_ref", "What is p6699 used for?", all=["safety chain"])
q("part_ref", "How many of part p6689 are needed on KRB3?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "part p6686 is fitted in which step of the winch post", all=["Tighten U-bolts"])
q("part_ref", "the part p6697 is what, and in which product is it installed", all=["latch lever", "CPH9"])
q("part_ref", "On the winch post, how many of p6686 are used?", pattern=r"\b4\b|\bfour\b")

# refuse 8
q("refuse", "the tightening torque of the U-bolts on WNP8 is specified as what?", refuse=True)
q("refuse", "How long does the pressing of the bow stop bushing on the winch post take?", refuse=True)
q("refuse", "Which grease grade is specified for the keel roller bracket's spindle?", refuse=True)
q("refuse", "the supplier of the safety chain on the coupling head is which company", refuse=True)
q("refuse", "What is the total assembly time of the winch post WNP8?", refuse=True)
q("refuse", "The first operation on the jockey wheel clamp JWC5 is which?", refuse=True)
q("refuse", "What does the coupling jig cost?", refuse=True)
q("refuse", "what is the permitted ball load of the CPH9 coupling head", refuse=True)

Path(__file__).resolve().parent.joinpath("questions.jsonl").write_text(
    "".join(json.dumps(x, ensure_ascii=False) + "\n" for x in Q), encoding="utf-8")
print(len(Q))
