"""Write questions.jsonl of the blind396 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_questions.py

Every question is written by hand; the expectations follow the documents in docs/ as `kb show --json`
reads them (times in seconds as stored). Products: AHM6 (docs/ahm6-routing.md), HGC3
(docs/hgc3-work-instruction.txt, document order), TDK9 (docs/tdk9-routing.xlsx), TDP7
(docs/tdp7-assembly.docx, no times).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def has_all(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "I've got a technician on the heater suction mount AHM6 who's setting up the station. "
     "Which operation do they begin with?", {"all": ["Clamp mount bracket"]}),
    ("first_last", "Caller says their AHM6 mounts are nearly done. What is the last thing that happens to them "
     "before they leave the bench?", {"all": ["Pull test"]}),
    ("first_last", "Someone on the thermostat dial knob line, TDK9, is asking what the opening op on the routing is.",
     {"all": ["Load dial base"]}),
    ("first_last", "Tech on TDK9 wants to know how that routing finishes up - which op is the final one?",
     {"all": ["Rotation check"]}),
    ("first_last", "A guy building the heater guard clamp HGC3 asks: what's the final step in his instruction?",
     {"all": ["Clamp test"]}),
    ("first_last", "For the thermostat dial panel TDP7, the operator wants to know what closes out the job.",
     {"all": ["Function check"]}),

    # product_tools (5)
    ("product_tools", "A team lead is kitting a bench for the AHM6 heater mount. Can you give me every tool that "
     "routing calls for?",
     {"all": ["bracket fixture", "arbor press", "clip pliers", "deburring tool", "torque driver",
              "label applicator", "pull tester"]}),
    ("product_tools", "We're moving HGC3 to a new cell and the tech needs the full list of tools that go with it.",
     {"all": ["holding fixture", "grommet tool", "rubber mallet", "torque driver", "thread gauge",
              "test glass panel"]}),
    ("product_tools", "What tooling does the TDK9 dial knob need across the whole routing? The technician wants "
     "all of it listed.",
     {"all": ["dial nest", "pot insertion tool", "soldering iron", "spring tweezers", "arbor press",
              "torque driver", "pad printer", "ohmmeter"]}),
    ("product_tools", "Caller is on the thermostat dial panel, TDP7. Which tools are used to build it, start to end?",
     {"all": ["panel fixture", "ESD tweezers", "spring tweezers", "soldering iron", "snap fixture", "hex key",
              "test power supply"]}),
    ("product_tools", "Quick one from the TDP7 station: do they need a torque driver anywhere in that build?",
     {"yes": False}),

    # product_parts (4)
    ("product_parts", "Stores is picking parts for a batch of AHM6 suction mounts. Which part numbers go into one?",
     {"ids": ["p11940", "p11941", "p11942", "p11944", "p11945", "p11946"]}),
    ("product_parts", "The technician wants the bill of parts for the HGC3 guard clamp, with part numbers please.",
     {"ids": ["p11954", "p11955", "p11956", "p11945", "p11957"]}),
    ("product_parts", "Which parts are consumed building a TDK9 thermostat knob? List them all.",
     {"ids": ["p11947", "p11948", "p11949", "p11952", "p11950", "p11951", "p11953"]}),
    ("product_parts", "For the dial panel TDP7, the kitting person needs every part that goes in.",
     {"ids": ["p11958", "p11959", "p11952", "p11943", "p11953"]}),

    # before_after (7)
    ("before_after", "On AHM6, the operator is about to stick on the depth scale. Which steps feed directly into "
     "that one and have to be finished first?",
     {"all": ["Deburr clip edges", "Mount cable guide"], "none": ["Pull test"]}),
    ("before_after", "AHM6 again: once the suction cups are pressed onto the studs, what is the next step that "
     "waits on that?",
     {"all": ["Mount cable guide"], "none": ["Deburr clip edges", "Pull test"]}),
    ("before_after", "Tech on TDK9 wants to press the dial shaft on. Everything that has to be done before that, "
     "all the way back to the start - what is it?",
     {"all": ["Load dial base", "Insert potentiometer", "Solder leads", "Fit detent spring"],
      "none": ["Fit knob cap", "Print scale", "Rotation check"]}),
    ("before_after", "On the TDK9 knob, what comes directly after op 60, fitting the knob cap?",
     {"all": ["Print scale"], "none": ["Rotation check", "Press dial shaft"]}),
    ("before_after", "TDP7 operator asks: before I lock the dial ring, which operations have to be complete "
     "immediately ahead of it?",
     {"all": ["Solder LED wires", "Snap dial ring"], "none": ["Function check"]}),
    ("before_after", "On the dial panel TDP7, does fitting the detent spring have to wait until the indicator LED "
     "has been put in?",
     {"yes": False}),
    ("before_after", "Heater guard clamp HGC3: the jaw has just been slid onto the rail. What's the very next step?",
     {"all": ["Screw clamp jaw"], "none": ["Fit thumb screw", "Clamp test"]}),

    # times (7)
    ("times", "Planner is costing the AHM6 heater mount. How long does one take in total, all steps added up?",
     {"pattern": r"\b365\b"}),
    ("times", "The AHM6 operator is timing himself on step 3. How long is that step supposed to take?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "On AHM6, the technician says the pulling check at the end feels slow. What time does the routing "
     "allow for it?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Line balancing for the TDK9 dial knob: what is the total work content for one knob, in seconds?", {"pattern": r"\b340\b"}),
    ("times", "TDK9: how much time is given for soldering the pot's leads onto the terminal strip?",
     {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Caller on HGC3 wants the total time for building one guard clamp.",
     {"pattern": r"\b270\b|4\.5 min"}),
    ("times", "HGC3 tech asks how long they get for checking that the clamp holds on the test glass.",
     {"pattern": r"\b90\b|1\.5 min"}),

    # counts (6)
    ("counts", "New operator on the AHM6 suction mount asks how many steps there are in the routing.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Technician on the thermostat knob TDK9 wants to know how many operations the routing has.",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "For HGC3, how many different tools does the operator need to have at hand?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Kitting is setting up bins for the TDP7 dial panel. How many different parts go into one?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "Stores asks how many distinct part numbers the TDK9 knob uses.", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Counting tools on the AHM6 heater mount line: how many different ones are there?",
     {"pattern": r"\b7\b|\bseven\b"}),

    # products_using (6)
    ("products_using", "Maintenance wants to take a torque driver away for calibration. Which products are built "
     "with one?",
     {"pattern": has_all("AHM6", "TDK9", "HGC3"), "none": ["TDP7"]}),
    ("products_using", "The arbor press is going down for repair tomorrow. Which of our products need it?",
     {"pattern": has_all("AHM6", "TDK9"), "none": ["HGC3", "TDP7"]}),
    ("products_using", "The soldering iron at our station is being swapped out. Which products is it used on?",
     {"pattern": has_all("TDK9", "TDP7"), "none": ["AHM6", "HGC3"]}),
    ("products_using", "Purchasing asks where part p11945 is used - which products?",
     {"pattern": has_all("AHM6", "HGC3"), "none": ["TDK9", "TDP7"]}),
    ("products_using", "We're short on detent springs. Which products would that hold up?",
     {"pattern": has_all("TDK9", "TDP7"), "none": ["AHM6", "HGC3"]}),
    ("products_using", "A technician lost the spring tweezers. Which products' assembly uses them?",
     {"pattern": has_all("TDK9", "TDP7"), "none": ["AHM6", "HGC3"]}),

    # loose_step (6)
    ("loose_step", "On the AHM6 mount, the bit where the label with the depth markings goes on - what tool does "
     "that use?",
     {"all": ["label applicator"]}),
    ("loose_step", "AHM6 tech asks about the step where they smooth off the rough edges of the clips. Which tool "
     "is that?",
     {"all": ["deburring tool"]}),
    ("loose_step", "TDK9: the part where the temperature numbers get printed round the rim - what does the "
     "operator use for it?",
     {"all": ["pad printer"]}),
    ("loose_step", "On TDK9, the step where the shaft gets pushed down onto the pot spindle: which tool?",
     {"all": ["arbor press"]}),
    ("loose_step", "TDP7 panel: the step where the little light goes into the frame window - which part number "
     "is fitted there?",
     {"ids": ["p11959"]}),
    ("loose_step", "HGC3 operator asks about where the rubber rings get pushed into the cage ends. What tool do "
     "they need?",
     {"all": ["grommet tool"]}),

    # part_ref (5)
    ("part_ref", "Technician found a bag labelled p11957. What is that part?", {"all": ["thumb screw"]}),
    ("part_ref", "How many of part p11942 does one AHM6 mount take?", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "Someone's asking what p11955 is and how many go into each clamp.",
     {"all": ["grommet"], "pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "A tech on the dial panels wants to know in which step part p11943 goes in.", {"all": ["Snap dial ring"]}),
    ("part_ref", "A caller has a loose part p11948 on the bench and does not recognise it. What is it?", {"all": ["potentiometer"]}),

    # refuse (8): the documents cannot answer these
    ("refuse", "Planner wants to know how long a TDP7 dial panel takes to assemble in total.", {"refuse": True}),
    ("refuse", "On TDP7, how many seconds does soldering the LED wires take?", {"refuse": True}),
    ("refuse", "What torque should the cable guide screws on AHM6 be tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the suction cups for the AHM6 heater mount?", {"refuse": True}),
    ("refuse", "What temperature should the soldering iron be set to for the TDK9 leads?", {"refuse": True}),
    ("refuse", "What does one HGC3 guard clamp cost to make?", {"refuse": True}),
    ("refuse", "What resistance value is the potentiometer in the TDK9 knob?", {"refuse": True}),
    ("refuse", "A caller asks for the first step of the thermostat dial TDK4. What is it?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
