"""Write questions.jsonl of the blind546 held-out set (run from this folder).

Every expectation was checked by hand against the documents in docs/ and `kb show <ID> --json`
(times in seconds as stored). The engine was never run on these questions.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "I've got a tech on the line who's setting up the SBV2 sear burner valve for the first time. What's the very first thing he does to it?",
     {"all": ["Clamp valve body"]}),
    ("first_last", "Caller's on the infrared burner valve, IRV4. He says the routing sheet is long and he just wants to know which operation closes it out.",
     {"all": ["Leak test"]}),
    ("first_last", "Technician building rotary piezo igniters, RPI5 — where does the job start?",
     {"all": ["Place housing"]}),
    ("first_last", "same guy on RPI5 asks what the final step is before the igniter goes in the box",
     {"all": ["Spark test"]}),
    ("first_last", "A lady from the module cell wants to know how the BSG7 battery spark generator is started off — what's step one?",
     {"all": ["Load module housing"]}),
    ("first_last", "He's finishing a batch of SBV2 valves. What is the last operation on those?",
     {"all": ["Leak test"]}),

    # product_tools
    ("product_tools", "Technician is kitting out a bench for the SBV2 sear burner valve. Can you give me every tool he'll need for the whole routing?",
     {"all": ["valve fixture", "plug insertion tool", "torque gauge", "orifice press", "torque driver", "knob press", "leak tester"]}),
    ("product_tools", "He wants the full tool list for IRV4, start to finish, so nothing's missing on the cart.",
     {"all": ["valve fixture", "O-ring tool", "spindle driver", "magnet press", "torque driver", "open-end spanner", "knob press", "leak tester"]}),
    ("product_tools", "For the rotary piezo igniter RPI5, what tools does the work instruction call for?",
     {"all": ["igniter nest", "crystal tweezers", "spring hook", "crimp pliers", "snap fixture", "spark gap gauge"]}),
    ("product_tools", "New starter on the BSG7 cell asked me which tools he has to have at his station. Could you list them all?",
     {"all": ["module nest", "torque driver", "contact press", "crimp pliers", "soldering iron", "snap fixture", "spark gap gauge"]}),
    ("product_tools", "Quick one from the floor: does the BSG7 spark generator need a soldering iron anywhere in its build?",
     {"yes": True}),

    # product_parts
    ("product_parts", "Stores are asking for the complete parts list for one SBV2 sear burner valve — all the part numbers please.",
     {"ids": ["p14440", "p14441", "p14443", "p14444", "p14445", "p14449"]}),
    ("product_parts", "He's picking parts for an IRV4 infrared valve and wants every part number that goes into it.",
     {"ids": ["p14446", "p14447", "p14448", "p14450", "p14444", "p14449", "p14452", "p14445"]}),
    ("product_parts", "What parts make up the RPI5 rotary piezo igniter? The kitting guy needs the numbers.",
     {"ids": ["p14453", "p14454", "p14456", "p14455", "p14458"]}),
    ("product_parts", "Customer's tech asks which components are used to build BSG7, with their part numbers.",
     {"ids": ["p14451", "p14457", "p14449", "p14459", "p14455", "p14442"]}),

    # before_after
    ("before_after", "On the SBV2 the tech is at the bonnet screwing. He asks what has to be done immediately before he can put the bonnet on.",
     {"all": ["Check plug rotation", "Press outlet orifice"]}),
    ("before_after", "He's just pressed the outlet orifice into an SBV2. What does he do next with it?",
     {"all": ["Screw bonnet"], "none": ["Insert tapered plug"]}),
    ("before_after", "SBV2 again: he wants to know whether the tapered plug has to be in before he presses the outlet orifice.",
     {"yes": False}),
    ("before_after", "Caller on IRV4 says the thermocouple connection is held up. He wants to know everything that has to be finished, all the way back, before he can connect the thermocouple.",
     {"all": ["Load valve body", "Fit inlet O-rings", "Insert needle spindle", "Press safety magnet", "Screw bonnet"],
      "none": ["Fit control knob", "Leak test"]}),
    ("before_after", "For IRV4 op 50, the bonnet screwing, which operations feed straight into it?",
     {"all": ["Fit inlet O-rings", "Insert needle spindle"], "none": ["Press safety magnet"]}),
    ("before_after", "On the BSG7 he's about to solder the contact wires. Which steps have to be done directly before that one?",
     {"all": ["Screw circuit board", "Press battery contacts"], "none": ["Crimp electrode lead"]}),
    ("before_after", "RPI5 technician has just hooked the hammer spring on. He asks what comes after that.",
     {"all": ["Connect electrode lead"], "none": ["Insert piezo crystal"]}),

    # times
    ("times", "How long is step 4 on the SBV2 supposed to take? He thinks he's slow on it.",
     {"pattern": r"\b40\b"}),
    ("times", "He wants the allowed time for the leak test on the sear burner valve SBV2.",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the total assembly time for one SBV2 if you add all the steps up?",
     {"pattern": r"\b300\b|\b5 min"}),
    ("times", "For the IRV4, op 30 — what's the standard time on that one?",
     {"pattern": r"\b45\b"}),
    ("times", "Planner asks me for the total work content of the IRV4 infrared burner valve, all operations together.",
     {"pattern": r"\b330\b|\b5\.5 min"}),
    ("times", "On the BSG7 the soldering of the contact wires — how much time is allowed for it?",
     {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Tech says the BSG7 takes him ages. What should a whole unit take according to the instruction?",
     {"pattern": r"\b450\b|\b7\.5 min"}),

    # counts
    ("counts", "How many steps are there in the SBV2 routing altogether?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "He's counting operations on the IRV4 sheet — how many should there be?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many steps does the RPI5 igniter instruction have?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many different tools does someone need for RPI5?",
     {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "He asks how many distinct tools the IRV4 routing uses.",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "For the BSG7, how many different part numbers are on the build?",
     {"pattern": r"\b6\b|\bsix\b"}),

    # products_using
    ("products_using", "Maintenance wants to take the torque driver away for calibration. Which products would that hold up?",
     {"pattern": both("SBV2", "IRV4", "BSG7"), "none": ["RPI5"]}),
    ("products_using", "The electrode lead p14455 is short in stores. Which products is that lead built into?",
     {"pattern": both("RPI5", "BSG7"), "none": ["SBV2", "IRV4"]}),
    ("products_using", "He's asking which assemblies the control knob p14445 goes on.",
     {"pattern": both("SBV2", "IRV4"), "none": ["RPI5", "BSG7"]}),
    ("products_using", "The snap fixture is broken. Which of our products use it?",
     {"pattern": both("RPI5", "BSG7"), "none": ["SBV2", "IRV4"]}),
    ("products_using", "Which products get a leak test on the leak tester?",
     {"pattern": both("SBV2", "IRV4"), "none": ["RPI5", "BSG7"]}),
    ("products_using", "We're running low on the M4 screws. Which products use them?",
     {"pattern": both("SBV2", "IRV4", "BSG7"), "none": ["RPI5"]}),

    # loose_step
    ("loose_step", "On the SBV2 there's a bit where the little brass jet gets pushed into the outlet side. Which operation is that?",
     {"all": ["outlet orifice"]}),
    ("loose_step", "He says on the sear valve there's a step where you twist the plug back and forth to feel if it's stiff. What's that step called?",
     {"all": ["Check plug rotation"]}),
    ("loose_step", "IRV4: when the flame-failure magnet thing goes into the back of the body, what tool is he meant to use?",
     {"all": ["magnet press"]}),
    ("loose_step", "On the IRV4 there's the job where the thermocouple gets plugged in and nipped up. Which tool does that call for?",
     {"all": ["open-end spanner"]}),
    ("loose_step", "RPI5 — the part where the spring gets hooked over the cam peg, what does he use for that?",
     {"all": ["spring hook"]}),
    ("loose_step", "On BSG7, the step where the lid clicks on over the board — which part goes on there?",
     {"ids": ["p14442"]}),

    # part_ref
    ("part_ref", "Tech found a loose p14443 on his bench. What is it and where does it go?",
     {"all": ["orifice"]}),
    ("part_ref", "How many of p14447 go into one valve?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "He's holding a bag labelled p14459 — which product is it for and at which step?",
     {"all": ["BSG7"], "pattern": r"battery contact"}),
    ("part_ref", "what is p14454?",
     {"all": ["piezo crystal"]}),
    ("part_ref", "Someone asked about p14452 — what is that part and which product uses it?",
     {"all": ["thermocouple", "IRV4"]}),

    # refuse
    ("refuse", "How long is the spark test on the RPI5 igniter supposed to take?",
     {"refuse": True}),
    ("refuse", "What's the total build time for one RPI5 rotary piezo igniter?",
     {"refuse": True}),
    ("refuse", "He wants the torque setting for the bonnet screws on the SBV2.",
     {"refuse": True}),
    ("refuse", "What leak rate is acceptable on the IRV4 leak test before a valve gets rejected?",
     {"refuse": True}),
    ("refuse", "Who supplies the piezo crystal stacks for the rotary igniter?",
     {"refuse": True}),
    ("refuse", "Caller's asking about the side burner module SBM3 — what's its first operation?",
     {"refuse": True}),
    ("refuse", "On the RPI5 spark test, what gap should the spark gap gauge be set to?",
     {"refuse": True}),
    ("refuse", "Is the SBV2 outlet orifice sized for propane or for natural gas? The customer is converting a grill.",
     {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
