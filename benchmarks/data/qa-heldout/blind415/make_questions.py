"""Write questions.jsonl of the blind415 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` reads them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last (6)
    ("first_last", "Could you tell me which operation the TRH4 remote sensor head starts with?",
     {"all": ["Place head housing"]}),
    ("first_last", "On the TRH4 head, what's the very last thing we do before it leaves the station?",
     {"all": ["Stroke test"]}),
    ("first_last", "What is the final operation on the VAD3 adapter routing?",
     {"all": ["Leak test"]}),
    ("first_last", "Where does the TEH6 thermostat build begin - which step comes first?",
     {"all": ["Mount base plate"]}),
    ("first_last", "And which step closes out the TEH6 assembly?",
     {"all": ["Display test"]}),
    ("first_last", "For the angle adapter AAD7, what do we do first?",
     {"all": ["Clamp angle body"]}),

    # product_tools (5)
    ("product_tools", "Could you tell me which tools the operator needs to build a TRH4 head?",
     {"all": ["assembly nest", "sensor gripper", "pin pusher", "snap press", "clip pliers", "torque driver",
              "stroke gauge"]}),
    ("product_tools", "I'm setting up the VAD3 cell - what equipment and tools does the routing call for?",
     {"all": ["collet fixture", "O-ring tool", "sleeve press", "torque driver", "pin pusher", "laser marker",
              "leak test bench"]}),
    ("product_tools", "Please list all the tooling used across the TEH6 programmable thermostat instruction.",
     {"all": ["assembly fixture", "torque driver", "pin pusher", "ESD tweezers", "hook wrench", "battery gauge",
              "snap press", "function tester"]}),
    ("product_tools", "What tools do we have to put at the bench for the AAD7 angle adapter?",
     {"all": ["collet fixture", "O-ring tool", "gear tweezers", "torque driver", "grease dispenser",
              "leak test bench"]}),
    ("product_tools", "Is the pin pusher needed anywhere on the AAD7 angle adapter?",
     {"yes": False}),

    # product_parts (4)
    ("product_parts", "Could you send me the full parts list, with part numbers, for the TRH4 head?",
     {"ids": ["p12260", "p12261", "p12262", "p12263", "p12264", "p12265", "p12266"]}),
    ("product_parts", "Which part numbers go into one VAD3 radiator valve adapter?",
     {"ids": ["p12266", "p12267", "p12268", "p12269", "p12270"]}),
    ("product_parts", "What components does the TEH6 thermostat consist of?",
     {"ids": ["p12265", "p12271", "p12272", "p12273", "p12274", "p12275", "p12276", "p12277"]}),
    ("product_parts", "I need the material list for AAD7 - which parts are used?",
     {"ids": ["p12266", "p12269", "p12278", "p12279"]}),

    # before_after (7)
    ("before_after", "On TRH4, which steps feed directly into fitting the union nut?",
     {"all": ["Fit pressure pin", "Set limit clips"],
      "none": ["Stroke test", "Insert remote sensor", "Snap on scale ring"]}),
    ("before_after", "What all has to be finished on a TRH4 before the limit clips can be set?",
     {"all": ["Place head housing", "Snap on scale ring"],
      "none": ["Insert remote sensor", "Fit pressure pin", "Fit union nut", "Stroke test"]}),
    ("before_after", "Once the adapter body is clamped on VAD3 (op 10), which operations can start straight away?",
     {"all": ["Fit O-ring", "Drive grub screws"],
      "none": ["Press clamping sleeve", "Insert extension pin", "Laser mark", "Leak test"]}),
    ("before_after", "Does driving the grub screws on VAD3 have to wait until the O-ring is fitted?",
     {"yes": False}),
    ("before_after", "Could you tell me everything that must be done on the TEH6 before the union nut goes on?",
     {"all": ["Mount base plate", "Screw drive motor", "Insert spindle"],
      "none": ["Fit circuit board", "Insert batteries", "Snap front cover", "Display test"]}),
    ("before_after", "On the TEH6, what is the step that immediately follows fitting the circuit board?",
     {"all": ["Insert batteries"], "none": ["Attach union nut", "Snap front cover", "Display test"]}),
    ("before_after", "AAD7: what's the next operation right after the bevel gears are inserted?",
     {"all": ["Drive grub screws"], "none": ["Clamp angle body", "Fit O-ring"]}),

    # times (7)
    ("times", "How long is step 2 on the TRH4 head?",
     {"pattern": r"\b50\b"}),
    ("times", "How much time is planned for screwing the union nut onto the TRH4 housing?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "What is the total assembly time of one TRH4?",
     {"pattern": r"\b395\b|\b6 ?min(ute)?s?,? (and )?35\b"}),
    ("times", "Could you tell me the time for operation 40 on VAD3?",
     {"pattern": r"\b45\b"}),
    ("times", "Adding up all the operations, how long does a VAD3 adapter take to build?",
     {"pattern": r"\b230\b|\b3 ?min(ute)?s?,? (and )?50\b"}),
    ("times", "How long does greasing the gears take on the AAD7?",
     {"pattern": r"\b30\b"}),
    ("times", "What's the overall work content for the AAD7 angle adapter?",
     {"pattern": r"\b255\b|\b4 ?min(ute)?s?,? (and )?15\b"}),

    # counts (6)
    ("counts", "How many steps are there in the TRH4 routing?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations does the TEH6 instruction have?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Could you tell me how many steps the AAD7 angle adapter takes?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools are used on the VAD3 adapter?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools does the TEH6 build call for?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers are in the AAD7 adapter?",
     {"pattern": r"\b4\b|\bfour\b"}),

    # products_using (6)
    ("products_using", "Which of our products use the torque driver?",
     {"pattern": both("TRH4", "VAD3", "TEH6", "AAD7")}),
    ("products_using", "Could you tell me which products need the pin pusher?",
     {"pattern": both("TRH4", "VAD3", "TEH6"), "none": ["AAD7"]}),
    ("products_using", "On which products is the snap press used?",
     {"pattern": both("TRH4", "TEH6"), "none": ["VAD3", "AAD7"]}),
    ("products_using", "Which products go over the leak test bench?",
     {"pattern": both("VAD3", "AAD7"), "none": ["TRH4", "TEH6"]}),
    ("products_using", "The O-ring p12266 - which products is it fitted in?",
     {"pattern": both("TRH4", "VAD3", "AAD7"), "none": ["TEH6"]}),
    ("products_using", "Which products use the grub screws p12269?",
     {"pattern": both("VAD3", "AAD7"), "none": ["TRH4", "TEH6"]}),

    # loose_step (6)
    ("loose_step", "On TRH4, which tool do we use for the bit where the pin gets pushed into the bellows?",
     {"all": ["pin pusher"]}),
    ("loose_step", "Which TRH4 step is the one where the clips go into the scale ring to limit the setting range?",
     {"all": ["Set limit clips"]}),
    ("loose_step", "How long does the engraving of the valve type code on the VAD3 collar take?",
     {"pattern": r"\b35\b"}),
    ("loose_step", "On VAD3, what is the operation called where the slotted sleeve is pressed into the bore?",
     {"all": ["Press clamping sleeve"]}),
    ("loose_step", "What tool is used on the TEH6 when the AA cells go into the battery compartment?",
     {"all": ["battery gauge"]}),
    ("loose_step", "For the AAD7, which part number goes in when the gears are put into the gear chamber?",
     {"ids": ["p12279"]}),

    # part_ref (5)
    ("part_ref", "What is p12264 for?",
     {"all": ["limit clip"]}),
    ("part_ref", "How many of part p12269 are needed on one VAD3?",
     {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "How many p12276 go into a TEH6?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Could you tell me what part p12270 is?",
     {"all": ["extension pin"]}),
    ("part_ref", "In which TEH6 step is p12265 fitted?",
     {"all": ["Attach union nut"]}),

    # refuse (8)
    ("refuse", "What torque should the union nut on the TRH4 be tightened to?",
     {"refuse": True}),
    ("refuse", "What is the allowed leak rate in the VAD3 leak test?",
     {"refuse": True}),
    ("refuse", "Who is the supplier of the geared motor in the TEH6?",
     {"refuse": True}),
    ("refuse", "Which grease type is specified for the gears on the AAD7?",
     {"refuse": True}),
    ("refuse", "How long does the display test on the TEH6 take?",
     {"refuse": True}),
    ("refuse", "What laser power is set for marking the VAD3 collar?",
     {"refuse": True}),
    ("refuse", "How much does the remote sensor of the TRH4 cost?",
     {"refuse": True}),
    ("refuse", "Could you tell me the first operation on the TRH9 head?",
     {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
