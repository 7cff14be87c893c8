"""Write questions.jsonl of the blind255 held-out set (run from this folder). Expectations follow docs/ and kb show."""
import json
from pathlib import Path

def q(cat, text, **expect):
    return {"category": cat, "question": text, "expect": expect}

Q = [
    # first_last 6
    q("first_last", "What's the very first thing done when building PNC7?", all=["Mount barrel tube"]),
    q("first_last", "Which operation finishes off the PNC7 cylinder?", all=["Mount position sensor"]),
    q("first_last", "How does assembly of the VTB4 valve terminal start?", all=["Mount manifold base"]),
    q("first_last", "Last step on VTB4?", all=["Leak test"]),
    q("first_last", "On the compact cylinder CCY3, what do we begin with?", all=["Clamp body"]),
    q("first_last", "what is the final operation for ccy3", all=["Leak test"]),
    # product_tools 5
    q("product_tools", "Which tools do I need to assemble PNC7?",
      all=["cylinder vice", "seal mandrel", "seal press", "torque wrench", "leak tester", "hex key"]),
    q("product_tools", "List all the tooling used on the VTB4 line.",
      all=["assembly fixture", "O-ring pick", "torque wrench", "connector pliers", "leak tester"]),
    q("product_tools", "What tools does the CCY3 build call for?",
      all=["soft-jaw vice", "seal mandrel", "seal press", "circlip pliers", "hex key", "leak tester"]),
    q("product_tools", "Which tool is used in step 1 of PNC7?", all=["cylinder vice"]),
    q("product_tools", "For VTB4 step 5, what tool do I pick up?", all=["connector pliers"]),
    # product_parts 4
    q("product_parts", "Give me every part that goes into PNC7.",
      ids=["p4780", "p4781", "p4782", "p4783", "p4784", "p4785", "p4786", "p4787", "p4789"]),
    q("product_parts", "What parts make up the VTB4 valve terminal?",
      ids=["p4790", "p4791", "p4792", "p4793", "p4794", "p4795"]),
    q("product_parts", "Which part numbers are needed for a CCY3?",
      ids=["p4796", "p4797", "p4791", "p4798", "p4799", "p4789"]),
    q("product_parts", "What parts are used when fitting the rear end cap on PNC7?", ids=["p4786", "p4787"]),
    # before_after 7
    q("before_after", "What has to be finished right before the PNC7 leak test can start?",
      all=["Mount front end cap", "Fit rear end cap"], none=["Mount position sensor"]),
    q("before_after", "On PNC7, what must be done before the rear end cap goes on?",
      all=["Mount barrel tube"], none=["Press rod seal", "Insert piston rod"]),
    q("before_after", "Before I can connect the valve coils on VTB4, which operations need to be complete, all the way back?",
      all=["Mount solenoid valves", "Plug interface module", "Fit port O-rings", "Mount manifold base"],
      none=["Fit end plates", "Leak test"]),
    q("before_after", "What comes next on VTB4 once the interface module is plugged in?",
      all=["Connect valve coils"], none=["Fit port O-rings", "Mount solenoid valves"]),
    q("before_after", "Which steps can start directly after the manifold base is mounted on VTB4?",
      all=["Fit port O-rings", "Plug interface module"], none=["Leak test", "Fit end plates"]),
    q("before_after", "In CCY3, what follows pressing the rod wiper?", all=["Fit circlip"], none=["Clamp body"]),
    q("before_after", "PNC7: after the rod seal is pressed in, what's the next job?",
      all=["Mount front end cap"], none=["Fit rear end cap", "Insert piston rod"]),
    # times 7
    q("times", "How long does the leak test take on PNC7?", pattern=r"\b180\b|\b3 min"),
    q("times", "What is the total assembly time for PNC7?", pattern=r"\b545\b"),
    q("times", "How many seconds is step 3 of VTB4?", pattern=r"\b150\b"),
    q("times", "Total time to build one VTB4?", pattern=r"\b475\b"),
    q("times", "How long is step 2 on the PNC7 routing?", pattern=r"\b60\b|\b1 min"),
    q("times", "VTB4 - how much time is allowed for putting the O-rings in the ports?", pattern=r"\b40\b"),
    q("times", "On PNC7, how long does fitting the rear end cap take?", pattern=r"\b90\b"),
    # counts 6
    q("counts", "How many steps are there in the PNC7 routing?", pattern=r"\b7\b|seven"),
    q("counts", "How many operations does CCY3 have?", pattern=r"\b6\b|six"),
    q("counts", "How many different tools are used on VTB4?", pattern=r"\b5\b|five"),
    q("counts", "How many distinct parts does VTB4 have?", pattern=r"\b6\b|six"),
    q("counts", "How many solenoid valves go on a VTB4?", pattern=r"\b4\b|four"),
    q("counts", "Count the tools needed for CCY3.", pattern=r"\b6\b|six"),
    # products_using 6
    q("products_using", "Which products use the leak tester?", all=["PNC7", "VTB4", "CCY3"]),
    q("products_using", "Where is the torque wrench used?", all=["PNC7", "VTB4"], none=["CCY3"]),
    q("products_using", "Which products take the reed switch p4789?", all=["PNC7", "CCY3"], none=["VTB4"]),
    q("products_using", "What products are the O-rings p4791 fitted to?", all=["VTB4", "CCY3"], none=["PNC7"]),
    q("products_using", "Which assemblies need the seal press?", all=["PNC7", "CCY3"], none=["VTB4"]),
    q("products_using", "What products is a hex key used on?", all=["PNC7", "CCY3"], none=["VTB4"]),
    # loose_step 6
    q("loose_step", "On VTB4, which step is the one where the little rubber rings go into the ports?",
      all=["Fit port O-rings"]),
    q("loose_step", "PNC7: what tool is used when the seal gets pressed into the front cap?", all=["seal press"]),
    q("loose_step", "For CCY3, what tool do you use when the snap ring goes into its groove?", all=["circlip pliers"]),
    q("loose_step", "How long does wiring up the coils take on VTB4?", pattern=r"\b60\b|\b1 min"),
    q("loose_step", "On PNC7, what step is it where the sensor gets slid into the profile slot?",
      all=["Mount position sensor"]),
    q("loose_step", "CCY3 - which part goes in when the wiper is pressed into the cover?", ids=["p4798"]),
    # part_ref 5
    q("part_ref", "What is p4787?", all=["cushioning needle"]),
    q("part_ref", "How many of p4793 does a VTB4 need?", pattern=r"\b8\b|eight"),
    q("part_ref", "In which step is p4794 used?", all=["Plug interface module"]),
    q("part_ref", "what's part p4797", all=["magnetic piston"]),
    q("part_ref", "How many p4791 go into one CCY3?", pattern=r"\b2\b|two"),
    # refuse 8 (no part IDs)
    q("refuse", "What torque are the PNC7 cap screws tightened to?", refuse=True),
    q("refuse", "Who supplies the solenoid valves for VTB4?", refuse=True),
    q("refuse", "What is the cycle time of CCY3?", refuse=True),
    q("refuse", "How long does the leak test on CCY3 take?", refuse=True),
    q("refuse", "What is the hourly output target for the PNC7 line?", refuse=True),
    q("refuse", "What coil voltage do the VTB4 valves run on?", refuse=True),
    q("refuse", "How many operators work at the PNC7 station?", refuse=True),
    q("refuse", "What is the stroke length of the CCY3 cylinder?", refuse=True),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    out.write_text("".join(json.dumps(x) + "\n" for x in Q))
    from collections import Counter
    print(len(Q), Counter(x["category"] for x in Q))
