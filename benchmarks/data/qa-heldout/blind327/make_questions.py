"""Write questions.jsonl of the blind327 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` reads them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

CLV8_TOOLS = ["lever fixture", "bushing press", "soft-face mallet", "adjuster wrench", "torque wrench",
              "grease gun", "free-play gauge"]
CMC3_TOOLS = ["soft-jaw vice", "bore brush", "seal cone", "piston pusher", "circlip pliers", "boot pick",
              "torque wrench", "vacuum leak tester", "cap key"]
RMC9_TOOLS = ["soft-jaw vice", "piston pusher", "circlip pliers", "electric screwdriver", "torque wrench",
              "cap key", "vacuum leak tester", "multimeter"]
ACL6_TOOLS = ["lever fixture", "bushing press", "needle-nose pliers", "soft-face mallet", "torque wrench",
              "span gauge"]

CLV8_PARTS = ["p10800", "p10801", "p10802", "p10803", "p10804", "p10805"]
CMC3_PARTS = ["p10806", "p10808", "p10809", "p10810", "p10811", "p10812", "p10813", "p10814", "p10815"]
RMC9_PARTS = ["p10811", "p10812", "p10813", "p10814", "p10815", "p10816", "p10817", "p10818"]
ACL6_PARTS = ["p10800", "p10802", "p10803", "p10804", "p10807", "p10819"]


def w(pid: str) -> str:
    return rf"\b{pid}\b"


Q = [
    # first_last
    ("first_last", "What's the very first thing done when assembling CLV8?", {"all": ["Clamp lever perch"]}),
    ("first_last", "Which operation finishes off the CMC3 clutch master cylinder?", {"all": ["Fit reservoir cap"]}),
    ("first_last", "How does assembly of the radial brake master cylinder start?", {"all": ["Clamp cylinder body"]}),
    ("first_last", "what's the last thing we do on RMC9", {"all": ["Switch function check"]}),
    ("first_last", "On the adjustable clutch lever, which step comes first?", {"all": ["Clamp lever blade"]}),
    ("first_last", "Final operation for the CLV8 lever before it's done?", {"all": ["Lever action check"]}),
    # product_tools
    ("product_tools", "Which tools do I need to build CLV8?", {"all": CLV8_TOOLS}),
    ("product_tools", "List all the tooling used on the clutch master cylinder CMC3.", {"all": CMC3_TOOLS}),
    ("product_tools", "what tools does the radial brake master cylinder call for", {"all": RMC9_TOOLS}),
    ("product_tools", "Give me every tool that's used somewhere in the ACL6 work instruction.", {"all": ACL6_TOOLS}),
    ("product_tools", "Is a grease gun used anywhere on ACL6?", {"yes": False}),
    # product_parts
    ("product_parts", "Which parts go into the CLV8 clutch lever assembly?", {"ids": CLV8_PARTS}),
    ("product_parts", "What are all the part numbers on CMC3?", {"ids": CMC3_PARTS}),
    ("product_parts", "Can you list the components for RMC9, with part numbers?", {"ids": RMC9_PARTS}),
    ("product_parts", "what parts do I have to kit for the adjustable clutch lever", {"ids": ACL6_PARTS}),
    # before_after
    ("before_after", "On CLV8, which steps have to be done immediately before the pivot nut is tightened?",
     {"all": ["Fit lever blade", "Screw in cable adjuster"], "none": ["Grease pivot", "Lever action check"]}),
    ("before_after", "Before the pivot gets greased on CLV8, what all has to be finished first?",
     {"all": ["Clamp lever perch", "Press pivot bushing", "Fit lever blade", "Screw in cable adjuster",
              "Tighten pivot nut"], "none": ["Lever action check"]}),
    ("before_after", "Once the cup seal is on for CMC3, what's the next operation?",
     {"all": ["Insert piston"], "none": ["Lubricate bore"]}),
    ("before_after", "Which CMC3 operations depend, directly or further down the line, on the bore being lubricated?",
     {"all": ["Insert piston", "Fit circlip", "Fit dust boot", "Install banjo bolt", "Vacuum leak test",
              "Fit reservoir cap"], "none": ["Fit cup seal"]}),
    ("before_after", "On ACL6, does fitting the span adjuster have to wait until the pivot bushing is pressed in?",
     {"yes": False}),
    ("before_after", "For ACL6, what needs doing right before the blade can be mounted on the perch?",
     {"all": ["Press pivot bushing", "Fit span adjuster"], "none": ["Tighten pivot nut", "Span adjustment check"]}),
    ("before_after", "What comes after the banjo bolt is installed on RMC9?",
     {"all": ["Fit reservoir cap"], "none": ["Fit brake light switch", "Fit circlip"]}),
    # times
    ("times", "How long does step 4 on CLV8 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What's the total assembly time for the CLV8 clutch lever?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "How much time is allowed for the vacuum leak test on the clutch master cylinder?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "op 50 on CMC3 - how many seconds?", {"pattern": r"\b25\b"}),
    ("times", "If I add up every operation on CMC3, how long is one unit?", {"pattern": r"\b310\b"}),
    ("times", "How long does it take to put the span adjuster dial into the ACL6 blade?",
     {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "Total work content of the adjustable clutch lever?", {"pattern": r"\b390\b|\b6\.5 ?min"}),
    # counts
    ("counts", "How many steps are there in the CMC3 routing?", {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many operations does the radial brake master cylinder have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools does CLV8 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many copper washers go into one CMC3?", {"pattern": r"\b2\b|\btwo\b"}),
    ("counts", "how many distinct part numbers are on the ACL6 lever", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of tools used on the clutch master cylinder?", {"pattern": r"\b9\b|\bnine\b"}),
    # products_using
    ("products_using", "Which products use the bushing press?",
     {"all": ["CLV8", "ACL6"], "none": ["CMC3", "RMC9"]}),
    ("products_using", "What products is the torque wrench needed for?", {"all": ["CLV8", "CMC3", "RMC9", "ACL6"]}),
    ("products_using", "Where do we use circlip pliers?", {"all": ["CMC3", "RMC9"], "none": ["CLV8", "ACL6"]}),
    ("products_using", "Which products take the M6 lock nut p10804?",
     {"all": ["CLV8", "ACL6"], "none": ["CMC3", "RMC9"]}),
    ("products_using", "Which of our assemblies have a banjo bolt in them?",
     {"all": ["CMC3", "RMC9"], "none": ["CLV8", "ACL6"]}),
    ("products_using", "Is the multimeter used on more than one product? Which ones use it?",
     {"all": ["RMC9"], "none": ["CLV8", "CMC3", "ACL6"]}),
    # loose_step
    ("loose_step", "On CLV8, which step is the one where the bolt gets tapped through the lever?",
     {"all": ["Fit lever blade"]}),
    ("loose_step", "In CMC3, what's the operation where the rubber boot gets pulled over the end of the piston?",
     {"all": ["Fit dust boot"]}),
    ("loose_step", "Which RMC9 step is where the stop-lamp switch gets screwed into the body?",
     {"all": ["Fit brake light switch"]}),
    ("loose_step", "When the little dial goes into the blade on ACL6, what tool do they use?",
     {"all": ["needle-nose pliers"]}),
    ("loose_step", "What do we check the brake light switch's continuity with on the radial master cylinder?",
     {"all": ["multimeter"]}),
    ("loose_step", "For CLV8, which part goes in when the adjuster is screwed into the perch boss?",
     {"ids": ["p10805"]}),
    # part_ref
    ("part_ref", "What is p10819?", {"all": ["span adjuster"]}),
    ("part_ref", "How many of p10814 are fitted on RMC9?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Which CMC3 step uses part p10809?", {"all": ["Fit cup seal"]}),
    ("part_ref", "What role does p10800 have in CLV8?", {"all": ["base"]}),
    ("part_ref", "what's p10817 for", {"all": ["piston assembly"]}),
    # refuse
    ("refuse", "What torque value is the pivot nut tightened to on CLV8?", {"refuse": True}),
    ("refuse", "Which grease type goes into the CLV8 pivot?", {"refuse": True}),
    ("refuse", "How long does the vacuum leak test take on RMC9?", {"refuse": True}),
    ("refuse", "What brake fluid do we fill the RMC9 reservoir with?", {"refuse": True}),
    ("refuse", "Who supplies the banjo bolts?", {"refuse": True}),
    ("refuse", "What vacuum level does the CMC3 leak test have to hold?", {"refuse": True}),
    ("refuse", "What handlebar diameter is the adjustable clutch lever made for?", {"refuse": True}),
    ("refuse", "How many units of CMC3 does the line build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))
