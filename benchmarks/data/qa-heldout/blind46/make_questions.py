"""Write questions.jsonl of the blind46 held-out set (run from this folder).

Every question is written by hand; the expectations follow docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Rules: HELDOUT_RULES in assemplanner/bench/qa.py.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def only(present, absent):
    """Whole-word pattern: every product in `present` named; `absent` go to a `none` rule."""
    pat = "".join(rf"(?=[\s\S]*\b{p}\b)" for p in present)
    return {"pattern": pat, "none": list(absent)}


Q = [
    # first_last
    ("first_last", "Good morning, I am setting up the kitting trolleys for line 3 where the VAV box controllers "
     "are built. Could you tell me which operation the VBC4 starts with, so I know what has to sit at the first station?",
     {"all": ["Mount base plate"]}),
    ("first_last", "Hello, our end-of-line area is being rearranged next week and I have to decide where the "
     "test equipment goes. What is the very last thing done on the VBC4 controller before it leaves the line?",
     {"all": ["Stroke test"]}),
    ("first_last", "Hi there, we are starting a pilot batch of the duct humidistat and the operator asked me "
     "what she should do first. Which operation opens the HMS2 routing?",
     {"all": ["Load housing base"]}),
    ("first_last", "Dear colleague, for the CO2 sensor cell I am drafting the release checklist. Which step "
     "closes out the assembly of the CRS7, i.e. what is the final operation on it?",
     {"all": ["Calibrate CO2 reading"]}),
    ("first_last", "Good afternoon, the new hire on the condensate pump bench starts on Monday. When he picks up "
     "a fresh CDP3 job, what is the first operation he should carry out?",
     {"all": ["Place pump body"]}),
    ("first_last", "Hello, quality wants to know where in the sequence the pumps get their final check. "
     "Could you confirm which operation finishes the CDP3 process?",
     {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "Hi, I am ordering a duplicate set of station equipment for a second VBC4 line in the "
     "new hall. Could you list every tool the VAV box controller routing calls for, across all of its steps?",
     {"all": ["assembly fixture", "torque driver", "hex key", "ESD tweezers", "tube pliers", "crimping pliers",
              "stroke test rig"]}),
    ("product_tools", "Good morning, maintenance is doing the annual calibration round and needs an inventory. "
     "Which tools are used to build the HMS2 humidistat? Please give me the complete list.",
     {"all": ["housing nest", "element gripper", "seal press", "dial press", "soldering iron", "torque driver",
              "label printer", "reference hygrometer"]}),
    ("product_tools", "Dear all, we are moving the room CO2 sensor assembly to another bench and I want to be "
     "sure nothing gets left behind. What tools does the CRS7 instruction need, from the first step to the last?",
     {"all": ["assembly fixture", "ESD tweezers", "soldering station", "crimping pliers", "snap fixture",
              "programming adapter", "torque driver", "label printer", "gas test chamber"]}),
    ("product_tools", "Hello, I'm preparing the shadow board for the condensate pump workplace. Which tools "
     "appear in the CDP3 assembly process?",
     {"all": ["holding fixture", "impeller press", "needle-nose pliers", "valve press", "glue dispenser",
              "torque driver", "leak test bench"]}),
    ("product_tools", "Hi, purchasing asked me for the equipment budget of the pump cell. For the CDP3 pump, "
     "could you tell me all the tools and test gear an operator would handle during the build?",
     {"all": ["holding fixture", "impeller press", "needle-nose pliers", "valve press", "glue dispenser",
              "torque driver", "leak test bench"]}),
    # product_parts
    ("product_parts", "Good morning, I am setting up the bill of materials for the VBC4 in the ERP and want to "
     "cross-check it against the routing. Which part numbers go into the VAV box controller?",
     {"ids": ["p5101", "p5102", "p5103", "p5104", "p5105", "p5106", "p5107", "p5108", "p5109"]}),
    ("product_parts", "Hello, logistics is planning the supermarket racks for the humidistat line. Could you "
     "list all the parts, with their numbers, that the HMS2 consumes?",
     {"ids": ["p5111", "p5112", "p5113", "p5114", "p5115", "p5116", "p5117", "p5118", "p5104"]}),
    ("product_parts", "Dear colleague, for a cost review of the room sensor I need every component. Which parts "
     "are built into one CRS7?",
     {"ids": ["p5121", "p5122", "p5123", "p5124", "p5107", "p5126", "p5127", "p5128"]}),
    ("product_parts", "Hi, we are doing a kanban sizing exercise on the condensate pump. What parts does the "
     "CDP3 need? Part numbers please.",
     {"ids": ["p5131", "p5132", "p5133", "p5134", "p5135", "p5136", "p5137", "p5138"]}),
    # before_after
    ("before_after", "Hello, on the VBC4 line the shaft adapter station is often waiting. Once the shaft "
     "adapter has been coupled, which operation directly follows it?",
     {"all": ["Wire terminal block"], "none": ["Fit housing cover", "Stroke test"]}),
    ("before_after", "Good morning, I am checking the hand-offs on the VAV box controller. Which operations "
     "feed directly into wiring the terminal block on VBC4, i.e. its immediate predecessors?",
     {"all": ["Couple shaft adapter", "Connect pressure tubes"],
      "none": ["Mount base plate", "Fit damper motor", "Mount control board", "Fit housing cover", "Stroke test"]}),
    ("before_after", "Hi, I want to pre-stage the silicone tubes on the VBC4. Everything that has to be "
     "finished before the pressure tubes can be connected - what is it, including the indirect steps?",
     {"all": ["Mount control board", "Mount base plate"],
      "none": ["Fit damper motor", "Couple shaft adapter", "Wire terminal block"]}),
    ("before_after", "Dear colleague, on the HMS2 the housing base is loaded at the start. Which operations "
     "can begin right after loading the housing base?",
     {"all": ["Insert sensing element", "Mount setpoint dial"], "none": ["Seal probe tube", "Solder element leads"]}),
    ("before_after", "Hello, our soldering operator on the humidistat line keeps asking what she depends on. "
     "Which operations, directly or further upstream, must all be complete before soldering the element leads on HMS2?",
     {"all": ["Load housing base", "Insert sensing element", "Seal probe tube", "Mount setpoint dial"],
      "none": ["Fit lid", "Apply rating label", "Calibration check"]}),
    ("before_after", "Hi, on the CDP3 pump the glue station needs two inputs. Which operations come immediately "
     "before bonding the reservoir lid?",
     {"all": ["Insert float switch", "Press check valve"],
      "none": ["Place pump body", "Fit impeller", "Connect power cable", "Leak test"]}),
    ("before_after", "Good afternoon, I'm sequencing the CO2 sensor bench. After the board has been snapped "
     "into the housing on the CRS7, what is the next operation?",
     {"all": ["Flash firmware"], "none": ["Fit back cover", "Crimp supply leads"]}),
    # times
    ("times", "Hello, I am balancing the VBC4 line and step 6 looks like the bottleneck. How long does "
     "step 6 of the VAV box controller take?",
     {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Good morning, for the capacity model I need the full work content of one VAV box controller. "
     "What is the total assembly time of the VBC4 if you add up all the steps?",
     {"pattern": r"\b590\b|\b9 ?min(utes?)? (and )?50"}),
    ("times", "Hi, the climate chamber is shared with another product. On the HMS2, how long does the "
     "comparison against the reference hygrometer take?",
     {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "Dear colleague, I'm filling in the standard-cost sheet for the duct humidistat. What does the "
     "HMS2 routing add up to in total time?",
     {"pattern": r"\b365\b|\b6 ?min(utes?)? (and )?5 ?s"}),
    ("times", "Hello, the glue dispenser on the pump line is slow. How long is the step where the reservoir "
     "lid is glued on for the CDP3?",
     {"pattern": r"\b150\b|\b2\.5 ?min|\b2 ?min(utes?)? (and )?30"}),
    ("times", "Hi, I need to estimate how many pumps one operator can do per shift. What is the total time "
     "for assembling one CDP3 condensate pump?",
     {"pattern": r"\b530\b|\b8 ?min(utes?)? (and )?50"}),
    ("times", "Good afternoon, just a quick one about the condensate pump. How much time is planned for step 3 "
     "of CDP3?",
     {"pattern": r"\b35\b"}),
    # counts
    ("counts", "Hello, I'm sizing the number of stations for the VAV box controller. How many steps does "
     "the VBC4 routing have?",
     {"pattern": r"\b(8|eight)\b"}),
    ("counts", "Good morning, the CO2 sensor instruction is being translated and the translator charges per "
     "step. How many assembly steps are in the CRS7 instruction?",
     {"pattern": r"\b(9|nine)\b"}),
    ("counts", "Hi, for the line layout of the pump cell: how many operations does the CDP3 process consist of?",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "Dear colleague, our ERP team wants to know how many item master records to create for the "
     "humidistat. How many different part numbers does the HMS2 use?",
     {"pattern": r"\b(9|nine)\b"}),
    ("counts", "Hello, I'm counting fixtures and hand tools for the VBC4 line. How many distinct tools does "
     "the VAV box controller need? A tool used at two steps counts once.",
     {"pattern": r"\b(7|seven)\b"}),
    ("counts", "Hi, logistics asked how many different components feed the condensate pump line. How many "
     "different parts go into the CDP3?",
     {"pattern": r"\b(8|eight)\b"}),
    # products_using
    ("products_using", "Good morning, one of our torque drivers failed its calibration this morning. Which "
     "products need a torque driver somewhere in their assembly?",
     only(["VBC4", "HMS2", "CRS7", "CDP3"], [])),
    ("products_using", "Hello, the label printer is being replaced over the weekend and I need to warn the "
     "affected lines. Which products use the label printer?",
     only(["HMS2", "CRS7"], ["VBC4", "CDP3"])),
    ("products_using", "Hi, we only have two crimping pliers in the whole hall. Which of our products are "
     "built with crimping pliers?",
     only(["VBC4", "CRS7"], ["HMS2", "CDP3"])),
    ("products_using", "Dear colleague, the supplier of the M3 screws p5104 announced a delivery delay. Which "
     "products consume that part?",
     only(["VBC4", "HMS2"], ["CRS7", "CDP3"])),
    ("products_using", "Hello, we are switching the terminal block p5107 to a new vendor and need to requalify "
     "the affected products. Which products is it used in?",
     only(["VBC4", "CRS7"], ["HMS2", "CDP3"])),
    ("products_using", "Good afternoon, the assembly fixture needs a new clamping insert. Which products "
     "are clamped in the assembly fixture during their build?",
     only(["VBC4", "CRS7"], ["HMS2", "CDP3"])),
    # loose_step
    ("loose_step", "Hi, on the VBC4 the operator at the bit where the little hoses get pushed onto the "
     "board's sensor nipples lost her tool. Which tool does she need there?",
     {"all": ["tube pliers"]}),
    ("loose_step", "Hello, on the humidistat line the station where the O-ring goes onto the probe is "
     "being re-equipped. Which tool is used for that step on the HMS2?",
     {"all": ["seal press"]}),
    ("loose_step", "Good morning, IT is changing the software tooling. On the CRS7, what is used at the step "
     "where the software is loaded onto the board?",
     {"all": ["programming adapter"]}),
    ("loose_step", "Hi, the station where the non-return valve is pushed into the pump outlet has a worn "
     "insert. On the CDP3, which tool does that step use?",
     {"all": ["valve press"]}),
    ("loose_step", "Dear colleague, I'm checking the material at the VBC4 station where the motor wires get "
     "crimped and connected. Which part is consumed at that step?",
     {"ids": ["p5107"]}),
    ("loose_step", "Hello, on the room CO2 sensor the operators complain about the step where the main board "
     "is clicked into the front housing. Which tool is used there?",
     {"all": ["snap fixture"]}),
    # part_ref
    ("part_ref", "Hi, I found a box labelled p5135 in the pump area without any description. What is "
     "p5135 and where is it used?",
     {"all": ["check valve"]}),
    ("part_ref", "Good morning, for the VBC4 kit I need the right quantity of screws. How many of part "
     "p5104 go into one VAV box controller?",
     {"pattern": r"\b(4|four)\b"}),
    ("part_ref", "Hello, the CRS7 back cover kits seem short. How many p5127 are needed per sensor?",
     {"pattern": r"\b(2|two)\b"}),
    ("part_ref", "Dear colleague, the incoming inspection asks what part p5116 actually is. Could you tell me?",
     {"all": ["circuit board"]}),
    ("part_ref", "Hi, there is an open purchase requisition for p5106 and I don't recognise the number. What "
     "is that part?",
     {"all": ["silicone tube"]}),
    # refuse
    ("refuse", "Hello, I'm writing the screwdriver program for the VBC4 cover station. What tightening "
     "torque is specified for the cover screws?",
     {"refuse": True}),
    ("refuse", "Good morning, purchasing asked me to confirm the source of the NDIR sensor modules. Which "
     "supplier delivers them for the CRS7?",
     {"refuse": True}),
    ("refuse", "Hi, I'm balancing the CO2 sensor bench. How long does the calibration of the CO2 reading "
     "take on the CRS7?",
     {"refuse": True}),
    ("refuse", "Dear colleague, the electricians are wiring the test stand for the humidistat. What supply "
     "voltage does the HMS2 run on?",
     {"refuse": True}),
    ("refuse", "Hello, the leak test bench needs a setpoint. At what test pressure is the CDP3 leak test run?",
     {"refuse": True}),
    ("refuse", "Hi, a customer asked about our smoke damper actuator SDA9. Which operation does its assembly "
     "start with?",
     {"refuse": True}),
    ("refuse", "Good afternoon, controlling needs the material cost. How much does the pump motor in the "
     "CDP3 cost per piece?",
     {"refuse": True}),
    ("refuse", "Hello, for the capacity plan of the CO2 sensor cell: what is the total assembly time of one "
     "CRS7?",
     {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
