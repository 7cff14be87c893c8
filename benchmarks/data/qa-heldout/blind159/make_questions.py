"""Write questions.jsonl of the blind159 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*names: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in a multi-line answer."""
    return "(?s)" + "".join(rf"(?=.*\b{n}\b)" for n in names)


Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "We're setting up bench 3 in the rigging shop for the rope locks again after the holiday shutdown, "
  "and the new apprentice wants to know where to begin. On RLK4, what is the very first operation?",
  all=["Mount lock frame"])
q("first_last", "Our stage crew keeps asking when a rope lock counts as finished before it goes into the crate for "
  "the touring show. What's the closing operation on the RLK4 routing, the one that wraps it up?",
  all=["Rope hold test"])
q("first_last", "I'm writing the kitting list for the batten clamps (we make a few hundred for the new fly tower), "
  "and I need to know which operation the BTC7 instruction opens with.",
  all=["Place clamp body"])
q("first_last", "The loft blocks for the grid are assembled by the night shift and nobody has documented how the job "
  "ends. Last thing done on LFB3 before it leaves the bench?",
  all=["Sheave clearance check"])
q("first_last", "Counterweight arbors are big and awkward, so the cradle has to be free when we start. For CWA5, "
  "which operation starts the whole sequence off?",
  all=["Place bottom plate"])
q("first_last", "Sorry if this is obvious, I came over from the lighting side. With the counterweight arbor CWA5, what "
  "is done at the very end of the routing?",
  all=["Travel check"])

# product_tools (5)
q("product_tools", "Before we move the rope lock line to the other building I need a complete tool inventory so "
  "nothing gets left behind in the old shop. Which tools does the rope lock RLK4 need, all of them?",
  all=["frame fixture", "arbor press", "pin punch", "spring hook", "torque wrench", "ring pliers", "load test rig"])
q("product_tools", "Quality wants the tool calibration list for BTC7 updated by Friday; some of these haven't been "
  "checked since the last audit. Could you list every tool used across the BTC7 steps?",
  all=["clamp nest", "arbor press", "speed wrench", "torque wrench", "crimping tool", "label printer",
       "load test rig"])
q("product_tools", "We're quoting a second workstation for loft blocks for a theatre in Leeds, so I need to buy the "
  "tooling twice. What tools go into assembling the loft block?",
  all=["block fixture", "arbor press", "soft-face mallet", "torque wrench", "ring pliers", "feeler gauge"])
q("product_tools", "The arbor cell is getting a shadow board. To lay it out I have to know each tool the CWA5 routing "
  "calls for, whatever step it is in.",
  all=["assembly cradle", "rod wrench", "torque wrench", "track gauge"])
q("product_tools", "Quick one while I'm on the phone with the supplier: for the batten clamp, what's the full set of "
  "tools, from the nest at the start through to the test at the end?",
  all=["clamp nest", "arbor press", "speed wrench", "torque wrench", "crimping tool", "label printer",
       "load test rig"])

# product_parts (4)
q("product_parts", "Purchasing is building the bill of materials for the rope lock order (forty units for the opera "
  "house). Which part numbers does RLK4 consume in total?",
  ids=["p9440", "p9441", "p9442", "p9443", "p9444", "p9445", "p9447", "p9448"])
q("product_parts", "I'm reconciling the stores pick list for the batten clamps and two bins seem to be missing. Give "
  "me every part that goes into BTC7, with its part number.",
  ids=["p9450", "p9451", "p9452", "p9453", "p9446", "p9454", "p9445", "p9455", "p9456", "p9457"])
q("product_parts", "For the loft block LFB3, which parts are used? I need all of them for the ERP item master, the "
  "fasteners included.",
  ids=["p9460", "p9461", "p9462", "p9463", "p9464", "p9465", "p9445", "p9446", "p9466"])
q("product_parts", "The counterweight arbor is our heaviest kit and the forklift driver wants the pallet list. What "
  "are the parts of CWA5, by part number?",
  ids=["p9470", "p9471", "p9472", "p9445", "p9473", "p9474", "p9475", "p9476", "p9446"])

# before_after (7)
q("before_after", "On the rope lock the handle keeps getting mounted too early and then the springs can't be hooked. "
  "Which operations have to be finished directly before Mount lock handle on RLK4?",
  all=["Install locking cam", "Hook handle springs"], none=["Fit safety ring", "Rope hold test"])
q("before_after", "We want to pre-stage the locking cam on RLK4 in a separate cell. For that, what has to be done, "
  "directly or further back, before the locking cam can be installed?",
  all=["Mount lock frame", "Press cam bushing"], none=["Hook handle springs", "Mount lock handle"])
q("before_after", "Once the handle springs are hooked in on the rope lock, what is the operation that comes straight "
  "after that one?",
  all=["Mount lock handle"], none=["Press cam bushing", "Rope hold test"])
q("before_after", "Our batten clamp cell has two operators and I'd like the second one to start on the eye bolt as "
  "early as possible. On BTC7, which step must be done before Fit eye bolt?",
  all=["Place clamp body"], none=["Press jaw pad", "Thread T-screw"])
q("before_after", "The safety plate on the batten clamp is the critical one for the insurer. List everything on BTC7 "
  "that needs to be complete, at any distance, before the safety plate is bolted on.",
  all=["Place clamp body", "Press jaw pad", "Thread T-screw", "Fit eye bolt"],
  none=["Attach safety cable", "Proof load test"])
q("before_after", "We're thinking of stacking the spreader plates on the arbors in a buffer area. Which CWA5 "
  "operations have to be finished, directly or indirectly, before the spreader plates can be stacked?",
  all=["Place bottom plate", "Screw in arbor rods", "Mount top plate"], none=["Bolt guide shoes"])
q("before_after", "On the loft block the guard sometimes gets clipped on last-minute. After Fit rope guard on LFB3, "
  "what's the next operation?",
  all=["Sheave clearance check"], none=["Insert axle", "Press sheave bearings"])

# times (7)
q("times", "Industrial engineering asked me to re-time the cam work on the rope lock because the pin punch is new. "
  "How long is step 3 of RLK4 supposed to take?",
  pattern=r"\b60\b|\b1 min")
q("times", "For the opera house quote I have to put a labour figure against each rope lock. What is the total "
  "assembly time of RLK4, all steps added up?",
  pattern=r"\b430\b")
q("times", "The test rig is shared with the batten clamps and I'm booking slots. How much time does the proof load "
  "test take on a BTC7?",
  pattern=r"\b90\b|1\.5 min")
q("times", "We crimp a lot of cables in this shop and I'm comparing. On the batten clamp, how long is the operation "
  "where the safety cable gets looped and crimped?",
  pattern=r"\b50\b")
q("times", "Planning needs the standard hours for the batten clamp order. What's the summed time of all BTC7 "
  "operations?",
  pattern=r"\b305\b")
q("times", "Stacking five plates on an arbor seems slow to me when I watch the line. What time does the routing give "
  "for the spreader plate step on CWA5?",
  pattern=r"\b150\b|2\.5 min")
q("times", "Our customer wants a lead-time estimate per counterweight arbor, labour only. How long is the complete "
  "CWA5 routing, start to finish?",
  pattern=r"\b690\b|11\.5 min")

# counts (6)
q("counts", "I'm filling in the line balancing template and it asks for the number of work elements. How many steps "
  "does the rope lock RLK4 have?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "The loft block instruction came from the night shift and looked long to me. How many operations are "
  "in LFB3?",
  pattern=r"\b8\b|\beight\b")
q("counts", "The stores system charges per part number, not per piece, so: how many different part numbers are "
  "used on the batten clamp BTC7?",
  pattern=r"\b10\b|\bten\b")
q("counts", "For the Leeds workstation quote: how many distinct tools does a loft block LFB3 call for?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "The arbor cell looks under-tooled to me. How many different tools does CWA5 use altogether?",
  pattern=r"\b4\b|\bfour\b")
q("counts", "We only have one torque wrench at the batten clamp station and it's always in use. In how many BTC7 "
  "steps is the torque wrench needed?",
  pattern=r"\b2\b|\btwo\b")

# products_using (6)
q("products_using", "The torque wrenches are going out for calibration next week and I need to warn the lines. Which "
  "products use a torque wrench?",
  pattern=products("RLK4", "BTC7", "LFB3", "CWA5"))
q("products_using", "Our arbor press is leaking oil and might be down for a few days. Which of our products need the "
  "arbor press?",
  pattern=products("RLK4", "BTC7", "LFB3"), none=["CWA5"])
q("products_using", "The load test rig is booked out for the certification visit. Which products have a step on the "
  "load test rig?",
  pattern=products("RLK4", "BTC7"), none=["LFB3", "CWA5"])
q("products_using", "Somebody borrowed the ring pliers and I'm trying to figure out which lines will notice. Which "
  "products use ring pliers?",
  pattern=products("RLK4", "LFB3"), none=["BTC7", "CWA5"])
q("products_using", "There's a quality hold on a batch of M8 hex bolts, p9445, from the new fastener supplier. Which "
  "products is that part used in?",
  pattern=products("RLK4", "BTC7", "LFB3", "CWA5"))
q("products_using", "Same supplier, different problem: the nyloc nuts p9446 are short. Which products need p9446?",
  pattern=products("BTC7", "LFB3", "CWA5"), none=["RLK4"])

# loose_step (6)
q("loose_step", "On the batten clamp, the bit where the rubber pad gets pushed into the jaw: what tool is that done "
  "with?",
  all=["arbor press"])
q("loose_step", "The step on the BTC7 where the wire rope is looped through the eye and the ferrule squeezed on: "
  "which tool does it use?",
  all=["crimping tool"])
q("loose_step", "On the rope lock, when the two springs go onto the frame lugs, which tool do we use for that?",
  all=["spring hook"])
q("loose_step", "For the loft block, the moment the guard is clipped over the groove of the wheel: what tool?",
  all=["ring pliers"])
q("loose_step", "On the counterweight arbor, while the plates are slid down over the rods, which tool holds or does "
  "the job?",
  all=["assembly cradle"])
q("loose_step", "Loft block again: at the step where the bearings get pressed into the hub of the sheave, which "
  "part numbers are consumed?",
  ids=["p9461", "p9462"])

# part_ref (5)
q("part_ref", "There's an unlabelled box in stores with p9462 written on it in marker. What is p9462?",
  all=["ball bearing"])
q("part_ref", "How many of part p9475 go into one counterweight arbor? I have to order for twelve arbors.",
  pattern=r"\b5\b|\bfive\b")
q("part_ref", "The crimping supplier sent a quote for p9456. What is that part and where does it go?",
  all=["ferrule"])
q("part_ref", "In the loft block, how many of p9445 are used? The rope lock uses fewer, I think.",
  pattern=r"\b4\b|\bfour\b")
q("part_ref", "On the rope lock, which operation uses part p9444?",
  all=["Hook handle springs"])

# refuse (8)
q("refuse", "The loft blocks are going into a fixed-price contract and I need a labour figure. How long does it take "
  "to assemble one LFB3, in total?",
  refuse=True)
q("refuse", "The apprentice torqued the handle bolts on a rope lock by feel. What tightening torque in newton metres "
  "does the RLK4 instruction specify for them?",
  refuse=True)
q("refuse", "The WLL label gets printed at the end of the batten clamp routing. What working load limit in "
  "kilograms is printed on it for BTC7?",
  refuse=True)
q("refuse", "Who is the approved supplier for the safety cable on the batten clamp?",
  refuse=True)
q("refuse", "The structural engineer asked about the counterweight arbor: what steel grade are the CWA5 arbor rods "
  "made of?",
  refuse=True)
q("refuse", "For the rope lock RLK4, what is the largest rope diameter the lock is rated to hold?",
  refuse=True)
q("refuse", "How long does the sheave clearance check take on the loft block? The night shift say it is quick.",
  refuse=True)
q("refuse", "How many operators are planned for the counterweight arbor cell per shift?",
  refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
