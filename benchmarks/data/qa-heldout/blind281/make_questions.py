"""Write questions.jsonl of the blind281 held-out set (run from this folder). Facts from docs/ and `kb show`."""
import json
from pathlib import Path


def both(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(cat, text, **expect):
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last 6
q("first_last", "I'm on the drain pump line, DRP2. What's the very first thing you do?", all=["volute housing"])
q("first_last", "Got a tech asking how the DRP2 job wraps up - what's the final operation?", all=["Leak test"])
q("first_last", "Lower spray arm SPA5, what op does it start with?", all=["Place arm body"])
q("first_last", "what's the last thing done on the SPA5 before it leaves the station", all=["Flow test"])
q("first_last", "Circulation pump CPX6 - which step comes first?", all=["pump housing"])
q("first_last", "For the upper spray arm USA3, how does the routing end?", all=["Flow test"])
# product_tools 5
q("product_tools", "I need to kit out a station for the DRP2 drain pump. What tools will I need?",
  all=["housing fixture", "seal press", "impeller tool", "stator jig", "torque driver", "leak tester"])
q("product_tools", "List every tool used on the SPA5 spray arm please.",
  all=["arm nest", "nozzle press", "ultrasonic welder", "seal press", "torque driver", "flow test rig"])
q("product_tools", "Which tools does the CPX6 circulation pump call for?",
  all=["housing fixture", "seal press", "torque driver", "impeller tool", "crimp pliers", "hipot tester"])
q("product_tools", "Setting up for USA3 tomorrow, what tooling has to be at the bench?",
  all=["arm nest", "nozzle press", "seal press", "clip pliers", "flow test rig"])
q("product_tools", "Does the USA3 upper arm need the ultrasonic welder at all?", yes=False)
# product_parts 4
q("product_parts", "What parts go into a DRP2? Just give me the part numbers.",
  ids=["p10040", "p10041", "p10042", "p10043", "p10044"])
q("product_parts", "Parts list for the SPA5 lower spray arm?",
  ids=["p10050", "p10051", "p10052", "p10053", "p10054"])
q("product_parts", "Which part numbers are used building the CPX6?",
  ids=["p10045", "p10041", "p10046", "p10047", "p10044", "p10048", "p10049"])
q("product_parts", "I'm ordering stock for USA3 - what parts does it consume?",
  ids=["p10055", "p10051", "p10056", "p10057"])
# before_after 7
q("before_after", "On DRP2, what has to be finished before the motor gets screwed to the housing?",
  all=["Insert impeller", "Fit motor stator"], none=["Leak test"])
q("before_after", "DRP2: once the shaft seal is pressed in, what's the next step?",
  all=["Insert impeller"], none=["Fit motor stator", "Leak test"])
q("before_after", "Can the DRP2 stator be fitted right after the volute housing is mounted, without waiting on the seal? yes or no", yes=True)
q("before_after", "For SPA5, which ops must be done before the hub bushing is pressed?",
  all=["Clip nozzle inserts", "Weld end cap"], none=["Fit hub nut", "Flow test"])
q("before_after", "On the SPA5, what comes straight after the hub nut is fitted?",
  all=["Flow test"], none=["Weld end cap", "Clip nozzle inserts"])
q("before_after", "USA3 - before the retaining clip can be snapped on, what has to be done? everything, not just the step right before",
  all=["Clip nozzle inserts", "Press feed adapter", "Place arm body"], none=["Flow test"])
q("before_after", "On the CPX6 pump, what step follows fitting the heater element?",
  all=["Insert impeller"], none=["Insulation test"])
# times 7
q("times", "How long does the leak test on DRP2 take?", pattern=r"\b120\b|\b2 min")
q("times", "What's the total assembly time for one DRP2?", pattern=r"\b320\b")
q("times", "DRP2 step 4, how many seconds is that?", pattern=r"\b60\b|\b1 min")
q("times", "Time for op 30 on the SPA5?", pattern=r"\b25\b")
q("times", "Roughly how long does a whole SPA5 spray arm take end to end?", pattern=r"\b140\b")
q("times", "On the USA3, how long is the bit where the water gets run through the arm?", pattern=r"\b90\b|1\.5 min")
q("times", "Total cycle for the upper spray arm USA3?", pattern=r"\b170\b")
# counts 6
q("counts", "How many steps are in the DRP2 routing?", pattern=r"\b6\b|\bsix\b")
q("counts", "How many screws go into a DRP2?", pattern=r"\b3\b|\bthree\b")
q("counts", "How many nozzle inserts does one SPA5 arm need?", pattern=r"\b4\b|\bfour\b")
q("counts", "Number of different tools on the USA3?", pattern=r"\b5\b|\bfive\b")
q("counts", "CPX6 - how many different part numbers are on it?", pattern=r"\b7\b|\bseven\b")
q("counts", "How many steps does the USA3 upper spray arm have?", pattern=r"\b5\b|\bfive\b")
# products_using 6
q("products_using", "Which products use the torque driver?", pattern=both("drp2", "spa5", "cpx6"), none=["USA3"])
q("products_using", "The impeller tool is out for repair - which products does that hit?", pattern=both("drp2", "cpx6"), none=["SPA5", "USA3"])
q("products_using", "Who else uses the flow test rig besides SPA5?", pattern=r"\busa3\b", none=["DRP2", "CPX6"])
q("products_using", "Which products are built with shaft seal p10041?", pattern=both("drp2", "cpx6"), none=["SPA5", "USA3"])
q("products_using", "We're short on nozzle inserts p10051, which products are affected?", pattern=both("spa5", "usa3"), none=["DRP2", "CPX6"])
q("products_using", "What uses the housing fixture?", pattern=both("drp2", "cpx6"), none=["SPA5", "USA3"])
# loose_step 6
q("loose_step", "On the DRP2, which step is it where the seal gets pushed into the bore?", pattern=r"\b2\b|press shaft seal")
q("loose_step", "SPA5 - what tool do they use for the bit where the cap gets welded on?", all=["ultrasonic welder"])
q("loose_step", "CPX6, the step where the harness gets plugged on - what tool?", all=["crimp pliers"])
q("loose_step", "USA3: what part goes in when they press the adapter into the hub?", ids=["p10056"])
q("loose_step", "On the drain pump DRP2, when the motor is joined to the housing, what tool is that done with?", all=["torque driver"])
q("loose_step", "For the CPX6, where they do the high-voltage check between terminals and housing, what's the tester called?", all=["hipot tester"])
# part_ref 5
q("part_ref", "What is p10042?", all=["impeller"])
q("part_ref", "How many p10044 go into a CPX6?", pattern=r"\b4\b|\bfour\b")
q("part_ref", "p10053 - what is it and which step uses it?", all=["bushing"])
q("part_ref", "how many of p10051 in one USA3", pattern=r"\b3\b|\bthree\b")
q("part_ref", "Which product is p10047 for?", pattern=r"\bcpx6\b", none=["DRP2", "SPA5", "USA3"])
# refuse 8
q("refuse", "What torque do the DRP2 motor screws get tightened to?", refuse=True)
q("refuse", "How long does the CPX6 insulation test take?", refuse=True)
q("refuse", "What test voltage is used on the CPX6 hipot check?", refuse=True)
q("refuse", "Who is the supplier of the SPA5 nozzle inserts?", refuse=True)
q("refuse", "What's the weld energy setting on the ultrasonic welder for the SPA5 end cap?", refuse=True)
q("refuse", "What pressure should the DRP2 leak test hold?", refuse=True)
q("refuse", "What does a USA3 upper spray arm cost to build?", refuse=True)
q("refuse", "Which shift runs the CPX6 line?", refuse=True)

if __name__ == "__main__":
    Path(__file__).with_name("questions.jsonl").write_text("".join(json.dumps(x) + "\n" for x in Q))
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
