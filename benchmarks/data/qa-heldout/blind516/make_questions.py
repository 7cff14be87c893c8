"""Write questions.jsonl of the blind516 held-out set (run from this folder).

    /path/to/.venv/bin/python make_questions.py

Expectations follow docs/ as `kb show DKN4|SPS8|RDK2 --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "I've got a tech on the line building the DKN4 star drag knob. He's setting up the station and asks what the very first job is.",
  all=["Seat knob body"])
q("first_last", "Customer's technician finished most of a DKN4 and wants to know what the final operation on it is before it goes out.",
  all=["Check drag torque"])
q("first_last", "Caller works on spool shafts, SPS8. Where does the routing start, what's the first op?",
  all=["Clamp shaft"])
q("first_last", "Same guy on the SPS8 spool shaft says he wants to know what closes out the routing, the last thing done.",
  all=["Runout check"])
q("first_last", "Technician on the RDK2 lever drag knob: what does he begin with?",
  all=["Seat knob housing"])
q("first_last", "For the RDK2 lever knob, he's asking which operation wraps up the assembly.",
  all=["Mount drag lever"])

# product_tools (5)
q("product_tools", "A new hire is stocking the bench for the DKN4 drag knob and asked me for the complete list of tools she needs for the whole build.",
  all=["knob fixture", "washer tweezers", "grease syringe", "arbor press", "torque driver", "drag torque tester"])
q("product_tools", "Tech is kitting a cell for the SPS8 spool shaft. He wants every tool the routing calls for, start to finish.",
  all=["shaft vise", "arbor press", "pinion sleeve", "E-clip applicator", "torque driver", "pin punch", "dial indicator"])
q("product_tools", "He's moving the RDK2 lever drag knob to another bench and wants to know what tooling has to go with it, all of it.",
  all=["knob fixture", "washer tweezers", "grease syringe", "cam driver", "magnetic pick", "torque driver"])
q("product_tools", "The RDK2 bench has no press. The technician is asking whether the RDK2 build needs an arbor press at all.",
  yes=False)
q("product_tools", "Quick one from the shop floor: does the SPS8 spool shaft routing use a dial indicator anywhere?",
  yes=True)

# product_parts (4)
q("product_parts", "Purchasing rang: they need every part number that goes into one DKN4 star drag knob, the full list please.",
  ids=["p13940", "p13941", "p13942", "p13943", "p13944", "p13945", "p13946"])
q("product_parts", "The tech is pulling a kit for the SPS8 spool shaft and wants all of the part numbers on it.",
  ids=["p13950", "p13951", "p13952", "p13953", "p13954", "p13955", "p13956", "p13946"])
q("product_parts", "For the RDK2 lever drag knob, can you list which parts the assembly consumes? He wants the part numbers.",
  ids=["p13957", "p13941", "p13958", "p13949", "p13948", "p13959", "p13946"])
q("product_parts", "On the SPS8 shaft, he says only the press-fit parts worry him: which parts get put on with the arbor press?",
  ids=["p13951", "p13954"])

# before_after (7)
q("before_after", "Technician on DKN4 is about to fit the knob cap. He asks which operations feed directly into that step.",
  all=["Grease drag stack", "Press click pin"], none=["Check drag torque"])
q("before_after", "Once the knob body is seated on a DKN4, what can he go on to next? He says he's heard there's more than one option.",
  all=["Stack drag washers", "Press click pin"], none=["Fit knob cap", "Check drag torque"])
q("before_after", "He wants to grease the drag stack on the DKN4 and asked what all has to be finished before he's allowed to do that.",
  all=["Seat knob body", "Stack drag washers", "Insert belleville springs"], none=["Press click pin", "Fit knob cap", "Check drag torque"])
q("before_after", "On the SPS8 spool shaft, does the shaft seal have to wait until the E-clips are in? That's what he's asking.",
  yes=False)
q("before_after", "Before mounting the retainer plate on SPS8, which ops must all be done, directly or further up the line?",
  all=["Clamp shaft", "Press lower bearing", "Fit pinion gear", "Install E-clips", "Press shaft seal"],
  none=["Insert oscillation pin", "Runout check"])
q("before_after", "The SPS8 shaft is clamped in the vise. He wants to know which operations come immediately after that.",
  all=["Press lower bearing", "Press shaft seal"], none=["Fit pinion gear", "Runout check"])
q("before_after", "RDK2 tech just greased the washers. What's the very next operation he does?",
  all=["Insert drag cam"], none=["Seat knob housing", "Stack drag washers"])

# times (7)
q("times", "How long is the greasing step on the DKN4 star drag knob supposed to take? Step 4, he says.",
  pattern=r"\b60(\.0)? ?(s\b|sec)|\b1 min")
q("times", "Planning wants the total work content of one DKN4 drag knob, all steps added up.",
  pattern=r"\b365\b|6 min(ute)?s? (and )?5 s")
q("times", "On the DKN4, the tech asked how much time is allowed for the final torque test on the tester.",
  pattern=r"\b120\b|\b2 min")
q("times", "For the SPS8 spool shaft, what's the time on op 30?",
  pattern=r"\b40(\.0)? ?(s\b|sec)")
q("times", "The SPS8 line lead would like the summed cycle time for one spool shaft across the whole routing.",
  pattern=r"\b270\b|4\.5 min|4 min(ute)?s? (and )?30 s")
q("times", "He says on the spool shaft SPS8 there's a step where the seal gets pressed onto the top of the shaft, how many seconds is that?",
  pattern=r"\b30(\.0)? ?(s\b|sec)")
q("times", "DKN4 again: the time for putting the belleville springs in, please.",
  pattern=r"\b30(\.0)? ?(s\b|sec)")

# counts (6)
q("counts", "How many steps does the DKN4 star drag knob instruction have in total?",
  pattern=r"\b7\b|\bseven\b")
q("counts", "He's counting stations for the SPS8 spool shaft; how many operations are there on the routing?",
  pattern=r"\b8\b|\beight\b")
q("counts", "The RDK2 lever drag knob, how many steps is that build?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "Tech wants to know how many different tools the RDK2 needs.",
  pattern=r"\b6\b|\bsix\b")
q("counts", "How many distinct part numbers are on the SPS8 spool shaft? Not pieces, different parts.",
  pattern=r"\b8\b|\beight\b")
q("counts", "For the SPS8 routing, how many separate tools does the cell need?",
  pattern=r"\b7\b|\bseven\b")

# products_using (6)
q("products_using", "The torque driver at the cell is going out for calibration. He asks which of our products use a torque driver.",
  pattern=r"(?s)(?=.*\bDKN4\b)(?=.*\bSPS8\b)(?=.*\bRDK2\b)")
q("products_using", "Maintenance wants to take the arbor press offline. Which products would that hold up?",
  pattern=r"(?s)(?=.*\bDKN4\b)(?=.*\bSPS8\b)", none=["RDK2"])
q("products_using", "There's a shortage of the carbon drag washers, p13941. He wants to know which products are affected.",
  pattern=r"(?s)(?=.*\bDKN4\b)(?=.*\bRDK2\b)", none=["SPS8"])
q("products_using", "Stores asks where part p13946, the M2 screw, gets used; which products take it?",
  pattern=r"(?s)(?=.*\bDKN4\b)(?=.*\bSPS8\b)(?=.*\bRDK2\b)")
q("products_using", "The washer tweezers broke. Which products are built with the washer tweezers?",
  pattern=r"(?s)(?=.*\bDKN4\b)(?=.*\bRDK2\b)", none=["SPS8"])
q("products_using", "Quality is recalling the dial indicator. Which product uses it?",
  pattern=r"\bSPS8\b", none=["DKN4", "RDK2"])

# loose_step (6)
q("loose_step", "On the DKN4, he's asking about the bit where the cupped spring washers go on top of the stack. What's that operation called?",
  all=["Insert belleville springs"])
q("loose_step", "SPS8 tech: the part of the routing where the seal gets pushed down over the shaft end, which tool is used there?",
  all=["arbor press"])
q("loose_step", "DKN4: at the end they twist the knob through its whole range to feel the resistance. What do they use for that?",
  all=["drag torque tester"])
q("loose_step", "RDK2: she's at the step where the little ball and its spring drop into the lever bore. Which parts go in there?",
  ids=["p13948", "p13949"])
q("loose_step", "SPS8: the step where they spin the shaft between centres to see how much it wobbles, how long is it given?",
  pattern=r"\b60(\.0)? ?(s\b|sec)|\b1 min")
q("loose_step", "On DKN4, when the cap goes on and gets screwed down, which parts does he need at hand?",
  ids=["p13945", "p13946"])

# part_ref (5)
q("part_ref", "He found a bin labelled p13952 and wants to know what that part is for.",
  all=["pinion gear"])
q("part_ref", "On the RDK2, how many pieces of p13941 go into one knob?",
  pattern=r"\b4\b|\bfour\b")
q("part_ref", "Tech asks how many of part p13953 one SPS8 shaft takes.",
  pattern=r"\b2\b|\btwo\b")
q("part_ref", "What is p13957? Customer asked and I don't know the part.",
  all=["lever knob housing"])
q("part_ref", "He wants to know where p13944 is fitted, which product and which operation.",
  all=["DKN4", "Press click pin"])

# refuse (8)
q("refuse", "Technician on the RDK2 lever drag knob asks how long the drag cam insertion should take.", refuse=True)
q("refuse", "Planning wants the total cycle time of the RDK2 lever knob in seconds.", refuse=True)
q("refuse", "What torque are the knob cap screws on the DKN4 tightened to? He needs the Nm value.", refuse=True)
q("refuse", "For the SPS8 shaft, he's asking what runout tolerance the dial indicator check has to meet.", refuse=True)
q("refuse", "Who supplies the ball bearing for the SPS8 spool shaft? Purchasing wants the vendor name.", refuse=True)
q("refuse", "What material is the DKN4 knob cap made of? The customer says aluminium but wants it confirmed.", refuse=True)
q("refuse", "He's asking for the first step of the DKN9 drag knob.", refuse=True)
q("refuse", "Which brand of drag grease goes into the RDK2 washers?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for row in Q:
            f.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(r["category"] for r in Q)))
