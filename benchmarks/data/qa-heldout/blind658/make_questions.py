"""Write questions.jsonl of the blind658 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show BMT4|ACP7|WTM3 --json` prints them
(times in seconds as stored). Products by whole-word patterns.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "Tech here is about to start a BMT4 camera tilt mount. What's the very first thing they do?",
     {"all": ["Place base plate"]}),
    ("first_last", "Caller is on the antenna cap line, ACP7. Which operation does the routing end on?",
     {"all": ["RF check"]}),
    ("first_last", "Someone's building the WTM3 wall mount from scratch and wants to know what step one is.",
     {"all": ["Clamp wall plate"]}),
    ("first_last", "For the BMT4, the technician asks what the last job is before the mount is done.",
     {"all": ["Tilt test"]}),
    ("first_last", "Operator on ACP7 wants to know how the job begins - what's op one on that sheet?",
     {"all": ["Load cap shell"]}),
    ("first_last", "Last question from the WTM3 bench for now: what do they finish the wall tilt mount with?",
     {"all": ["Swing check"]}),
    # product_tools
    ("product_tools", "A tech is setting up a bench for the BMT4 tilt mount. Which tools will they need across the whole job?",
     {"all": ["mount fixture", "arbor press", "torque screwdriver", "hand roller", "hex key", "tilt gauge"]}),
    ("product_tools", "New station for the ACP7 antenna cap - can you list every tool the routing calls for?",
     {"all": ["cap nest", "whip insertion tool", "soldering iron", "arbor press", "torque screwdriver",
              "dispensing gun", "label printer", "network analyser"]}),
    ("product_tools", "The technician doing the WTM3 wall mount wants the full tool list, start to finish.",
     {"all": ["mount fixture", "arbor press", "hex key", "torque screwdriver", "clip pliers", "tilt gauge"]}),
    ("product_tools", "Quick one about the WTM3: does anyone need a soldering iron for it at any point?",
     {"yes": False}),
    ("product_tools", "Caller building BMT4 mounts asks whether the torque screwdriver is used anywhere on that product.",
     {"yes": True}),
    # product_parts
    ("product_parts", "Stores wants to kit the BMT4 tilt mount. Which part numbers go into it?",
     {"ids": ["p16320", "p16321", "p16322", "p16323", "p16324", "p16325", "p16326", "p16327", "p16328"]}),
    ("product_parts", "Can you give me all the part numbers used to build an ACP7 antenna cap?",
     {"ids": ["p16330", "p16331", "p16332", "p16333", "p16334", "p16323", "p16335", "p16336"]}),
    ("product_parts", "The WTM3 wall tilt mount - what parts does a technician need on hand for it?",
     {"ids": ["p16337", "p16321", "p16338", "p16339", "p16329"]}),
    ("product_parts", "On the ACP7 routing, which part is the base part everything gets built onto?",
     {"ids": ["p16330"], "all": ["cap shell"]}),
    # before_after
    ("before_after", "Tech on BMT4 is ready to put the camera cradle on. What has to be finished immediately before that?",
     {"all": ["Attach rubber feet", "Set tilt friction"]}),
    ("before_after", "On the BMT4, before the pivot pin can go in, which operations have to be done? Everything upstream, please.",
     {"all": ["Place base plate", "Press pivot bushings", "Fit tilt yoke"],
      "none": ["rubber feet", "Set tilt friction", "camera cradle", "Tilt test"]}),
    ("before_after", "The rubber feet are on a BMT4. What's the next operation that's waiting on them?",
     {"all": ["Attach camera cradle"], "none": ["Install pivot pin", "Set tilt friction"]}),
    ("before_after", "ACP7 op 50, fitting the end cap - which ops feed straight into it?",
     {"all": ["Solder feed wire", "Press seal ring"], "none": ["Fill cable exit", "Apply ID label"]}),
    ("before_after", "Once the cap shell is loaded on an ACP7, what can the operator move on to next?",
     {"all": ["Insert antenna whip", "Press seal ring"], "none": ["Fit end cap", "RF check"]}),
    ("before_after", "Technician wants to solder the feed wire on an ACP7. Which steps have to be completed before that one?",
     {"all": ["Load cap shell", "Insert antenna whip"], "none": ["Press seal ring", "Fit end cap"]}),
    ("before_after", "On the WTM3 they've just tightened the hinge. What's the following step?",
     {"all": ["Fit cable clips"], "none": ["Fit swing arm", "Press bushings"]}),
    # times
    ("times", "How long is step 3 on the BMT4 tilt mount supposed to take?",
     {"pattern": r"\b90\b|1\.5\s*min"}),
    ("times", "What's the total assembly time for one BMT4, all steps added up?",
     {"pattern": r"\b450\b|7\.5\s*min"}),
    ("times", "Soldering the feed wire on the ACP7 antenna cap - how much time is allowed for it?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "Planner is asking for the full work content of an ACP7, in seconds if you have it.",
     {"pattern": r"\b320\b"}),
    ("times", "The tilt test at the end of the BMT4 - how long does that run?",
     {"pattern": r"\b120\b|\b2\s*min"}),
    ("times", "On ACP7, op 40 - what's the standard time?",
     {"pattern": r"\b25\b"}),
    ("times", "How long should pressing the bushings into the yoke arms take on a BMT4?",
     {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps are there in the BMT4 routing?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Tech asks how many operations the WTM3 wall mount has in total.",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "For the ACP7, how many different tools are involved altogether?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many distinct tools does someone need for the WTM3?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different part numbers are on the BMT4 tilt mount?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many ops are listed on the ACP7 routing sheet?",
     {"pattern": r"\b8\b|\beight\b"}),
    # products_using
    ("products_using", "Maintenance wants to take the arbor press offline. Which products would that hold up?",
     {"pattern": both("BMT4", "ACP7", "WTM3")}),
    ("products_using", "Which of our products need the torque screwdriver somewhere in their assembly?",
     {"pattern": both("BMT4", "ACP7", "WTM3")}),
    ("products_using", "We're short on the M3 screws p16323. Which products use them?",
     {"pattern": both("BMT4", "ACP7"), "none": ["WTM3"]}),
    ("products_using", "Which products have pivot bushings in them?",
     {"pattern": both("BMT4", "WTM3"), "none": ["ACP7"]}),
    ("products_using", "The tilt gauge is out for calibration - which products can't be finished without it?",
     {"pattern": both("BMT4", "WTM3"), "none": ["ACP7"]}),
    ("products_using", "Somebody lost the hex key. What products use one?",
     {"pattern": both("BMT4", "WTM3"), "none": ["ACP7"]}),
    # loose_step
    ("loose_step", "On the antenna cap ACP7, what's the step called where the O-ring gets pushed into the groove?",
     {"all": ["Press seal ring"]}),
    ("loose_step", "ACP7 again - for the bit where they squirt the goo into where the cable comes out, what tool do they use?",
     {"all": ["dispensing gun"]}),
    ("loose_step", "On the BMT4 there's a step where the little feet get stuck on underneath. What's that operation called?",
     {"all": ["Attach rubber feet"]}),
    ("loose_step", "WTM3: when the clips that hold the cable get snapped onto the arm, what tool is that done with?",
     {"all": ["clip pliers"]}),
    ("loose_step", "On BMT4, the step where the nut gets tightened so the tilt is stiff enough - how long does it take?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("loose_step", "On the ACP7, after the wire gets soldered onto the whip, what's the next operation?",
     {"all": ["Fit end cap"]}),
    # part_ref
    ("part_ref", "Tech found a bag labelled p16324 at the BMT4 bench. What is it and what's it used for?",
     {"all": ["rubber feet"]}),
    ("part_ref", "How many of p16321 does one WTM3 take?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What is part p16335?",
     {"all": ["potting compound"]}),
    ("part_ref", "Which step is part p16339 used in?",
     {"all": ["Fit swing arm"]}),
    ("part_ref", "How many p16323 go into a single BMT4?",
     {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "How long does tightening the hinge take on the WTM3 wall mount?", {"refuse": True}),
    ("refuse", "What's the overall cycle time for building one WTM3?", {"refuse": True}),
    ("refuse", "What torque value should the friction nut on the BMT4 be set to?", {"refuse": True}),
    ("refuse", "Who supplies the antenna whip for the ACP7?", {"refuse": True}),
    ("refuse", "What's the pass limit for return loss at the ACP7 RF check?", {"refuse": True}),
    ("refuse", "What colour are the rubber feet on the BMT4 supposed to be?", {"refuse": True}),
    ("refuse", "What thread size is the hinge bolt on the WTM3?", {"refuse": True}),
    ("refuse", "How much does the label printer on the ACP7 line cost?", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))
