"""Write questions.jsonl of the blind372 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them (times in
seconds as stored). Products: RDH5 (refrigerator door hinge), IMV9 (ice maker inlet valve),
FDH3 (freezer door hinge, no times, document order), IDV7 (ice maker diverter valve).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


RDH5_TOOLS = ["hinge fixture", "arbor press", "spring hook", "grease dispenser", "torque driver", "door cycle tester"]
IMV9_TOOLS = ["valve nest", "screen pusher", "tweezers", "O-ring tool", "plunger guide", "torque driver", "leak tester"]
FDH3_TOOLS = ["hinge fixture", "washer applicator", "grease dispenser", "arbor press", "torque driver", "angle gauge",
              "label printer"]
IDV7_TOOLS = ["valve nest", "O-ring tool", "spool pusher", "torque driver", "crimping pliers", "flow test bench",
              "leak tester"]

Q = []


def q(category: str, question: str, **expect) -> None:
    Q.append({"category": category, "question": question, "expect": expect})


# ------------------------------------------------------------------ first_last (6)
q("first_last", "I've got an installer on the line who is about to build an RDH5 refrigerator door hinge. "
  "He wants to know what he should do first.", all=["Clamp hinge bracket"])
q("first_last", "Caller is finishing off a refrigerator door hinge, the RDH5. What is the last operation "
  "before it counts as done?", all=["Cycle test"])
q("first_last", "A technician rebuilding an IMV9 inlet valve for an ice maker asks: where does the job start, "
  "what's step one?", all=["Load valve body"])
q("first_last", "Customer is working through the IMV9 ice maker valve routing and wants to know which "
  "operation closes it out.", all=["Leak test"])
q("first_last", "Installer has the FDH3 freezer door hinge instructions in front of him but the last page is "
  "torn off. What's the final step?", all=["Apply label"])
q("first_last", "Someone on the IDV7 diverter valve asks what they begin with when they pick up a new housing.",
  all=["Load housing"])

# ------------------------------------------------------------------ product_tools (5)
q("product_tools", "An installer is packing a tool bag to assemble RDH5 hinges on site. Which tools will he "
  "need for the whole job?", all=RDH5_TOOLS, none=["valve nest", "leak tester", "label printer"])
q("product_tools", "We have a service partner setting up a bench for the IMV9 ice maker inlet valve. Could you "
  "list every tool the routing calls for?", all=IMV9_TOOLS, none=["arbor press", "spool pusher", "hinge fixture"])
q("product_tools", "For the freezer door hinge FDH3 the caller wants the complete list of tools, start to finish.",
  all=FDH3_TOOLS, none=["spring hook", "door cycle tester", "leak tester"])
q("product_tools", "Tech support question: what tooling does a person need to put together an IDV7 diverter valve?",
  all=IDV7_TOOLS, none=["screen pusher", "plunger guide", "arbor press"])
q("product_tools", "A workshop builds both the RDH5 and the FDH3 hinges on one bench. Which tools show up in "
  "both of those routings?",
  all=["hinge fixture", "arbor press", "grease dispenser", "torque driver"],
  none=["spring hook", "door cycle tester", "washer applicator", "angle gauge", "label printer"])

# ------------------------------------------------------------------ product_parts (4)
q("product_parts", "The installer wants to order a full kit of parts for one RDH5 door hinge. Which part "
  "numbers go into it?", ids=["p11540", "p11541", "p11542", "p11543", "p11544", "p11545"])
q("product_parts", "Caller asks for the parts list of the IMV9 ice maker inlet valve, with part numbers please.",
  ids=["p11546", "p11547", "p11548", "p11549", "p11550", "p11551", "p11552", "p11553"])
q("product_parts", "What parts does it take to build the freezer door hinge FDH3? They need the numbers for "
  "the stock check.", ids=["p11554", "p11555", "p11556", "p11557", "p11545"])
q("product_parts", "Quick one from a service tech who is stripping an IDV7 valve: which components, by part number, make it up?",
  ids=["p11558", "p11559", "p11553", "p11550"])

# ------------------------------------------------------------------ before_after (7)
q("before_after", "On the RDH5 hinge the installer is ready to put the hinge pin in. Which operations have to "
  "be finished directly before that?", all=["Press cam bushing", "Hook closer spring"],
  none=["Grease cam track", "Fit hinge cover", "Cycle test"])
q("before_after", "Customer says he has the hinge cover for the RDH5 in his hand. What all needs to have "
  "happened to the hinge before the cover can go on?",
  all=["Clamp hinge bracket", "Press cam bushing", "Hook closer spring", "Insert hinge pin", "Grease cam track"],
  none=["Cycle test"])
q("before_after", "Working on an IMV9 valve, the diaphragm has just been laid on the seat. What is the very "
  "next thing to do?", all=["Insert plunger"], none=["Leak test", "Fit flow washer"])
q("before_after", "The IMV9 technician wants to slide the solenoid coil on. Which steps must the coil step "
  "wait for directly?", all=["Fit flow washer", "Fit outlet O-rings", "Insert plunger"], none=["Leak test"])
q("before_after", "For the IDV7 diverter valve, what has to be completed right before they can run the flow test?",
  all=["Insert spool", "Crimp coil leads"], none=["Leak test"])
q("before_after", "The housing of the IDV7 is sitting in the nest now. Which operations can follow straight after "
  "that?", all=["Fit bore O-rings", "Mount solenoid coil"], none=["Leak test", "Flow test"])
q("before_after", "Caller on the FDH3 freezer hinge asks what step comes immediately before greasing the pivot boss.",
  all=["Fit nylon washer"], none=["Press pivot pin", "Attach door stop", "Check stop angle"])

# ------------------------------------------------------------------ times (7)
q("times", "How long should step 4 take on the RDH5 hinge? The installer thinks he's too slow.",
  pattern=r"\b60\b|\b1 min")
q("times", "Planning question for the RDH5 refrigerator hinge: what is the total assembly time if you add up "
  "all the steps?", pattern=r"\b390\b|6\.5 min|6 min(utes)? 30")
q("times", "On the IMV9 valve, how much time is allowed for seating the little washer behind the screen?",
  pattern=r"\b14\b")
q("times", "The customer wants the overall build time of one IMV9 ice maker inlet valve.",
  pattern=r"\b186\b|3 min(utes)? 6\b|3\.1 min")
q("times", "For the diverter valve IDV7, how long is rolling the O-rings into the bore supposed to take?",
  pattern=r"\b90\b|1\.5 min")
q("times", "Planning wants to quote IDV7 valves. What's the complete assembly time of one, all steps together?", pattern=r"\b480\b|\b8 min")
q("times", "The installer asks how long the last check on the RDH5, the open-close cycling, takes.",
  pattern=r"\b120\b|\b2 min")

# ------------------------------------------------------------------ counts (6)
q("counts", "An installer is writing up a checklist for the RDH5 door hinge. How many steps are there in the routing?", pattern=r"\b7\b|\bseven\b")
q("counts", "Installer is counting the operations for the ice maker inlet valve IMV9. How many are there?",
  pattern=r"\b8\b|\beight\b")
q("counts", "Caller is sorting a bag of seals before building an IDV7 diverter valve. How many O-rings go into one valve?", pattern=r"\b3\b|\bthree\b")
q("counts", "A partner is pricing a tool kit for the RDH5 hinge. How many different tools does the whole process use?",
  pattern=r"\b6\b|\bsix\b")
q("counts", "Our warehouse is setting up bins for the IDV7 valve. How many distinct part numbers does it have?", pattern=r"\b4\b|\bfour\b")
q("counts", "Installer has the freezer door hinge half built and is short on screws. How many screws hold the door stop down?", pattern=r"\b2\b|\btwo\b")

# ------------------------------------------------------------------ products_using (6)
q("products_using", "The torque driver at one of our partners is broken. Which products can't they build "
  "until it's replaced?", pattern=products("RDH5", "IMV9", "FDH3", "IDV7"))
q("products_using", "A customer wants to know which of our products need an arbor press.",
  pattern=products("RDH5", "FDH3"), none=["IMV9", "IDV7"])
q("products_using", "Our leak tester is going out for calibration next week. Which assemblies call for it?", pattern=products("IMV9", "IDV7"),
  none=["RDH5", "FDH3"])
q("products_using", "Stock question from the warehouse: which products are the O-rings p11553 used in?",
  pattern=products("IMV9", "IDV7"), none=["RDH5", "FDH3"])
q("products_using", "Part p11545, the M5 hex screw, is on back order. Which products does that hold up?",
  pattern=products("RDH5", "FDH3"), none=["IMV9", "IDV7"])
q("products_using", "The grease dispenser on the line keeps clogging. Which products use one somewhere in their assembly?",
  pattern=products("RDH5", "FDH3"), none=["IMV9", "IDV7"])

# ------------------------------------------------------------------ loose_step (6)
q("loose_step", "On the RDH5, there's a bit where the spring gets put under tension over the stop. What tool "
  "is used for that?", all=["spring hook"])
q("loose_step", "Installer on the refrigerator hinge RDH5 asks which tool he needs when the cover gets screwed "
  "down.", all=["torque driver"])
q("loose_step", "For the IMV9, the step where the little filter mesh gets pushed into the inlet: what do they "
  "use for it?", all=["screen pusher"])
q("loose_step", "On the ice maker inlet valve IMV9, which parts go in when the spring and the plunger are "
  "dropped into the tube?", ids=["p11548", "p11549"])
q("loose_step", "FDH3 question: at the point where they swing a door and see how far it opens, which tool do "
  "they read it with?", all=["angle gauge"])
q("loose_step", "On the IDV7, when they check that water comes out of each outlet in turn, what equipment is "
  "that done on?", all=["flow test bench"])

# ------------------------------------------------------------------ part_ref (5)
q("part_ref", "The installer found a loose part labelled p11542 in the RDH5 kit. What is it?",
  all=["cam bushing"])
q("part_ref", "Technician is counting stock for IDV7 builds. How many of part p11553 does one diverter valve take?", pattern=r"\b3\b|\bthree\b")
q("part_ref", "A caller found p11557 on a packing slip and doesn't recognise it. What is that part and what's it used for?", all=["door stop"])
q("part_ref", "In the IMV9 valve, at which step does p11551 get fitted?", pattern=r"Fit flow washer|step 3\b")
q("part_ref", "An installer is fitting RDH5 hinges on a row of fridges. How many p11545 screws are needed for one hinge?", pattern=r"\b3\b|\bthree\b")

# ------------------------------------------------------------------ refuse (8)
q("refuse", "The installer on the RDH5 wants to know what torque the hinge cover screws should be tightened to.",
  refuse=True)
q("refuse", "The line lead is timing the FDH3 freezer hinge build. How many seconds should pressing the pivot pin take?", refuse=True)
q("refuse", "Installer is hooking an IDV7 diverter valve up to the test rig. What test pressure is used for its leak test?", refuse=True)
q("refuse", "Purchasing is asking around about the ice maker valves. Who is the supplier of their solenoid coil?", refuse=True)
q("refuse", "Installer is out of grease halfway through an RDH5 hinge. Which brand or type of grease goes on its cam track?", refuse=True)
q("refuse", "Someone wiring up an IDV7 diverter valve on a test bench asks: what voltage does the coil run on?", refuse=True)
q("refuse", "A customer asks about the ice maker valve IMV4. What is its first assembly step?", refuse=True)
q("refuse", "A customer matching a replacement to her fridge asks what colour the hinge cover on the RDH5 is.", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
