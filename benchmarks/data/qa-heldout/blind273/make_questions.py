"""Write questions.jsonl of the blind273 held-out set (run from this folder)."""
import json
from pathlib import Path

Q = []
def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})

# first_last
q("first_last", "What's the very first thing done when building the VOX3 opener?", all=["Clamp base bracket"])
q("first_last", "Which operation finishes off the LAV7 actuator?", all=["Stroke test"])
q("first_last", "How does assembly of the RPV5 vent motor begin?", all=["Mount gearbox housing"])
q("first_last", "what is the last step on rpv5", all=["Function test"])
q("first_last", "Where do we start on the solar opener SVO4?", all=["Clamp frame"])
q("first_last", "Final operation for VOX3, please?", all=["Stroke test"])
# product_tools
q("product_tools", "Which tools do I need to build a VOX3?", all=["bracket fixture", "cylinder press", "spring hook", "torque driver", "stroke test rig"])
q("product_tools", "List every tool used on the LAV7 line.", all=["housing nest", "torque driver", "spindle press", "ESD tweezers", "soldering iron", "stroke test rig"])
q("product_tools", "What equipment goes into assembling RPV5?", all=["bracket fixture", "arbor press", "rack guide", "torque driver", "grease gun", "function test bench"])
q("product_tools", "Tools for the SVO4 solar vent opener?", all=["bracket fixture", "electric screwdriver", "cylinder press", "soldering iron", "stroke test rig"])
q("product_tools", "Does the RPV5 build need a soldering iron at any point?", yes=False)
# product_parts
q("product_parts", "Give me the full parts list for VOX3.", ids=["p5980", "p5981", "p5982", "p5983", "p5984", "p5985"])
q("product_parts", "Which parts go into the linear actuator LAV7?", ids=["p5984", "p5986", "p5987", "p5988", "p5989", "p5990", "p5991"])
q("product_parts", "What components make up an RPV5?", ids=["p5992", "p5993", "p5994", "p5985", "p5995"])
q("product_parts", "Parts needed for SVO4?", ids=["p5996", "p5997", "p5984", "p5981", "p5998"])
# before_after
q("before_after", "On VOX3, what has to be finished before the lift arms can be mounted?", all=["Insert wax cylinder", "Fit return springs"], none=["Attach window clip", "Stroke test"])
q("before_after", "What comes right after inserting the spindle on LAV7?", all=["Solder wiring"], none=["Close tube cover", "Stroke test", "Mount gear motor"])
q("before_after", "In LAV7, which operations must be done before the wiring is soldered, directly or indirectly?", all=["Load motor housing", "Mount gear motor", "Insert spindle", "Fit limit switches"], none=["Close tube cover", "Stroke test"])
q("before_after", "For SVO4, what directly follows clamping the frame?", all=["Mount solar panel", "Insert wax cylinder"], none=["Function test", "Connect controller"])
q("before_after", "On RPV5, what step comes immediately before greasing the gear mesh?", all=["Fit window clips"], none=["Function test", "Mount gearbox housing"])
q("before_after", "Which VOX3 steps can only happen once the return springs are in?", all=["Mount lift arms", "Attach window clip", "Stroke test"], none=["Clamp base bracket", "Insert wax cylinder"])
q("before_after", "Does fitting the limit switches on LAV7 depend on the spindle being inserted first?", yes=False)
# times
q("times", "How long does step 4 of VOX3 take?", pattern=r"\b90\b|1\.5 min")
q("times", "What's the total assembly time for LAV7?", pattern=r"\b390\b|6\.5 min")
q("times", "How much time is allowed for soldering the wiring on LAV7?", pattern=r"\b80\b")
q("times", "Total time to build one SVO4?", pattern=r"\b480\b|\b8 min")
q("times", "How long is the function test on the solar opener SVO4?", pattern=r"\b180\b|\b3 min")
q("times", "How long does it take to fit the return springs on VOX3?", pattern=r"\b60\b|\b1 min")
q("times", "Overall time for the VOX3 opener?", pattern=r"\b365\b")
# counts
q("counts", "How many steps are there in the LAV7 routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many operations does RPV5 have?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many different tools does SVO4 use?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many distinct parts are in VOX3?", pattern=r"\b6\b|\bsix\b")
q("counts", "Number of steps for SVO4?", pattern=r"\b5\b|\bfive\b")
q("counts", "How many different tools are needed on VOX3?", pattern=r"\b5\b|\bfive\b")
# products_using
q("products_using", "Which products use the torque driver?", pattern=r"(?s)(?=.*\bVOX3\b)(?=.*\bLAV7\b)(?=.*\bRPV5\b)", none=["SVO4"])
q("products_using", "Where is the bracket fixture used?", pattern=r"(?s)(?=.*\bVOX3\b)(?=.*\bRPV5\b)(?=.*\bSVO4\b)", none=["LAV7"])
q("products_using", "Which products need the stroke test rig?", pattern=r"(?s)(?=.*\bVOX3\b)(?=.*\bLAV7\b)(?=.*\bSVO4\b)", none=["RPV5"])
q("products_using", "What products is the soldering iron used on?", pattern=r"(?s)(?=.*\bLAV7\b)(?=.*\bSVO4\b)", none=["VOX3", "RPV5"])
q("products_using", "Which products contain the M5 screws p5984?", pattern=r"(?s)(?=.*\bVOX3\b)(?=.*\bLAV7\b)(?=.*\bSVO4\b)", none=["RPV5"])
q("products_using", "Which assemblies use part p5985?", pattern=r"(?s)(?=.*\bVOX3\b)(?=.*\bRPV5\b)", none=["LAV7", "SVO4"])
# loose_step
q("loose_step", "On VOX3, which tool is used for the bit where the wax cylinder gets pushed into the bracket?", all=["cylinder press"])
q("loose_step", "In LAV7, what tool do we use when the little limit switches get clipped in?", all=["ESD tweezers"])
q("loose_step", "For RPV5, what's used when the grease goes onto the teeth?", all=["grease gun"])
q("loose_step", "On SVO4, how long does hooking up the charge controller take?", pattern=r"\b90\b|1\.5 min")
q("loose_step", "On LAV7, what part goes on when the cover is slid over the tube?", ids=["p5991"])
q("loose_step", "In RPV5, which tool does the pinion shaft get pressed in with?", all=["arbor press"])
# part_ref
q("part_ref", "What is p5982?", all=["return spring"])
q("part_ref", "How many of p5984 does LAV7 take?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "What is part p5994 used for?", all=["rack bar"])
q("part_ref", "How many p5985 go into an RPV5?", pattern=r"\b2\b|\btwo\b")
q("part_ref", "what's p5998", all=["charge controller"])
# refuse
q("refuse", "What torque should the lift arm screws on VOX3 be tightened to?", refuse=True)
q("refuse", "What opening stroke in millimetres does the VOX3 opener reach?", refuse=True)
q("refuse", "How long does the RPV5 take to assemble?", refuse=True)
q("refuse", "Who supplies the gear motor for LAV7?", refuse=True)
q("refuse", "What voltage does the solar panel on SVO4 put out?", refuse=True)
q("refuse", "How much does one LAV7 actuator cost to build?", refuse=True)
q("refuse", "Which grease grade should be used on the RPV5 rack?", refuse=True)
q("refuse", "How many SVO4 units are made per shift?", refuse=True)

Path(__file__).resolve().parent.joinpath("questions.jsonl").write_text("".join(json.dumps(x) + "\n" for x in Q))
