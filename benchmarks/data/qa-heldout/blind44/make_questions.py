"""Write questions.jsonl of the blind44 held-out set (run from this folder).

    python make_questions.py

Expectations follow the committed documents in docs/ (times in seconds as the knowledge base stores them).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

DHH7_TOOLS = ["bearing press", "rotor tweezers", "chuck tool", "micro tweezers", "torque driver", "air test bench"]
SSC5_TOOLS = ["cartridge nest", "driver loading jig", "staple loader", "blade holder", "snap fixture",
              "torque driver", "label printer", "inspection microscope"]
OTS3_TOOLS = ["assembly fixture", "contact pliers", "ESD tweezers", "soldering iron", "torque driver",
              "lens suction cup", "lux meter"]
LGS6_TOOLS = ["blade fixture", "guide press", "UV curing lamp", "bearing press", "spring hook", "lux meter"]
DHH7_PARTS = ["p4801", "p4802", "p4803", "p4804", "p4805", "p4806", "p4807", "p4808"]
SSC5_PARTS = ["p4811", "p4812", "p4813", "p4814", "p4815", "p4816", "p4817", "p4818", "p4805"]
OTS3_PARTS = ["p4821", "p4822", "p4823", "p4824", "p4825", "p4826", "p4827"]
LGS6_PARTS = ["p4831", "p4832", "p4833", "p4834", "p4835", "p4836", "p4837"]

Q = [
    # first_last
    ("first_last", "What's the first thing done on the DHH7 head?", {"all": ["Press rear bearing"]}),
    ("first_last", "How does assembly of the stapler cartridge begin?", {"all": ["Load cartridge body"]}),
    ("first_last", "Which step closes out the otoscope build?", {"all": ["Light test"]}),
    ("first_last", "Last operation on LGS6?", {"all": ["Light check"]}),
    ("first_last", "What do we end the dental handpiece head with?", {"all": ["Run-in test"]}),
    ("first_last", "What's the final op on SSC5 before the cartridge leaves the cell?", {"all": ["Visual inspection"]}),
    # product_tools
    ("product_tools", "Which tools do I need at the station for DHH7?", {"all": DHH7_TOOLS}),
    ("product_tools", "What tooling does the laryngoscope blade call for?", {"all": LGS6_TOOLS}),
    ("product_tools", "List the equipment used to build the otoscope.", {"all": OTS3_TOOLS}),
    ("product_tools", "What tools go into putting an SSC5 cartridge together?", {"all": SSC5_TOOLS}),
    ("product_tools", "Which tool is the knife blade fitted with on SSC5?", {"all": ["blade holder"]}),
    # product_parts
    ("product_parts", "Which part numbers go into DHH7?", {"ids": DHH7_PARTS}),
    ("product_parts", "Give me the bill of materials for the laryngoscope blade.", {"ids": LGS6_PARTS}),
    ("product_parts", "What components are consumed when we build an OTS3?", {"ids": OTS3_PARTS}),
    ("product_parts", "Which parts end up in the surgical stapler cartridge?", {"ids": SSC5_PARTS}),
    # before_after
    ("before_after", "What comes right after Insert turbine rotor on DHH7?",
     {"all": ["Press front bearing"], "none": ["Fit chuck", "Run-in test"]}),
    ("before_after", "On the handpiece head, what has to be finished before the push-button cap can be screwed on?",
     {"all": ["Fit chuck", "Mount spray nozzles"], "none": ["Run-in test"]}),
    ("before_after", "On SSC5, which op follows op 40?", {"all": ["Insert sled"], "none": ["Snap retainer", "Fit cover"]}),
    ("before_after", "What must be done before op 50 on the stapler cartridge?",
     {"all": ["Load staples", "Fit knife blade"], "none": ["Snap retainer", "Fit cover"]}),
    ("before_after", "On OTS3, what does step 4 wait for?",
     {"all": ["Insert battery contacts", "Fit LED module"], "none": ["Attach otoscope head", "Light test"]}),
    ("before_after", "Everything that has to happen, directly or indirectly, before the latch spring goes into LGS6?",
     {"all": ["Press hinge pin", "Clamp blade"], "none": ["Insert light guide", "Cure adhesive", "Light check"]}),
    ("before_after", "Which operations come after Fit LED module on the otoscope, all the way to the end?",
     {"all": ["Solder LED leads", "Attach otoscope head", "Insert magnifier lens", "Mount speculum", "Light test"],
      "none": ["Insert battery contacts", "Mount handle body"]}),
    # times
    ("times", "How long does Press rear bearing take on DHH7?", {"pattern": r"\b45\b"}),
    ("times", "Time for step 4 of the dental handpiece head?", {"pattern": r"\b60\b"}),
    ("times", "What's the standard time of op 30 on SSC5?", {"pattern": r"\b55\b"}),
    ("times", "Total assembly time for one stapler cartridge?", {"pattern": r"\b280\b"}),
    ("times", "How much time does curing the adhesive take on the laryngoscope blade?", {"pattern": r"\b120\b"}),
    ("times", "What's the whole build time of LGS6?", {"pattern": r"\b450\b"}),
    ("times", "What is the total work content of DHH7?", {"pattern": r"\b380\b"}),
    # counts
    ("counts", "How many steps are there in the SSC5 routing?", {"pattern": r"\b9\b.*(step|operation|\bops?\b)"}),
    ("counts", "How many operations does the otoscope have?", {"pattern": r"\b8\b.*(step|operation)"}),
    ("counts", "Number of distinct parts in DHH7?", {"pattern": r"\b8\b.*(part|component)"}),
    ("counts", "How many different tools does the stapler cartridge line use?", {"pattern": r"\b8\b.*tool"}),
    ("counts", "How many part numbers does LGS6 have?", {"pattern": r"\b7\b.*(part|component)"}),
    ("counts", "How many titanium staples are loaded per SSC5 cartridge?", {"pattern": r"\b12\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"all": ["DHH7", "SSC5", "OTS3"], "none": ["LGS6"]}),
    ("products_using", "On which products is the bearing press used?", {"all": ["DHH7", "LGS6"], "none": ["SSC5", "OTS3"]}),
    ("products_using", "Who uses part p4805?", {"all": ["DHH7", "SSC5"], "none": ["OTS3", "LGS6"]}),
    ("products_using", "Which products get checked with the lux meter?", {"all": ["OTS3", "LGS6"], "none": ["DHH7", "SSC5"]}),
    ("products_using", "Which assemblies consume the M1.6 screws?", {"all": ["DHH7", "SSC5"], "none": ["OTS3", "LGS6"]}),
    ("products_using", "What products does the soldering iron get used on?",
     {"all": ["OTS3"], "none": ["DHH7", "SSC5", "LGS6"]}),
    # loose_step
    ("loose_step", "Where does the push-button chuck get fitted on DHH7?", {"all": ["Fit chuck"]}),
    ("loose_step", "Which step handles the knife on the stapler cartridge?", {"all": ["Fit knife blade"]}),
    ("loose_step", "At which step is the lens put into the otoscope?", {"all": ["Insert magnifier lens"]}),
    ("loose_step", "Which operation takes care of the hinge pin on LGS6?", {"all": ["Press hinge pin"]}),
    ("loose_step", "When does the lot label go on the SSC5?", {"all": ["Apply lot label"]}),
    ("loose_step", "Where do the battery contacts get pressed in on OTS3?", {"all": ["Insert battery contacts"]}),
    # part_ref
    ("part_ref", "What is p4813?", {"all": ["titanium staple"]}),
    ("part_ref", "Which step fits p4836?", {"all": ["Mount hook-on fitting"]}),
    ("part_ref", "How many p4812 go into one cartridge?", {"pattern": r"\b6\b"}),
    ("part_ref", "What's p4824 and at which step is it used?", {"all": ["otoscope head", "Attach otoscope head"]}),
    ("part_ref", "In which step does p4802 get installed?", {"all": ["Press rear bearing"]}),
    # refuse
    ("refuse", "What torque are the push-button cap screws tightened to on the handpiece head?", {"refuse": True}),
    ("refuse", "What colour is the stapler cartridge cover?", {"refuse": True}),
    ("refuse", "Who supplies the fibre light guide for the laryngoscope blade?", {"refuse": True}),
    ("refuse", "How much does the LED module of the otoscope cost?", {"refuse": True}),
    ("refuse", "How long does it take to assemble one otoscope?", {"refuse": True}),
    ("refuse", "What are the assembly steps for the ophthalmoscope OPH2?", {"refuse": True}),
    ("refuse", "What happens at step 12 of the dental handpiece head?", {"refuse": True}),
    ("refuse", "What intensity does the UV curing lamp run at on LGS6?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
