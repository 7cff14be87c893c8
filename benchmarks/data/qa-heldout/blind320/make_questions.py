"""Write questions.jsonl of the blind320 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Written blind: no engine answer was seen.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def products(*ids):
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = []


def q(category, question, **expect):
    Q.append({"category": category, "question": question, "expect": expect})


# first_last (6)
q("first_last", "what do we start with on the loh3 hinge", all=["Clamp frame leaf"])
q("first_last", "last op on pca8 before it leaves the cell?", all=["Stroke check"])
q("first_last", "sph5 first thing to do", all=["Clamp hinge leaf"])
q("first_last", "whats the final step for the sph5 spring hinge", all=["Closing force check"])
q("first_last", "tca2 which step comes 1st", all=["Clamp track"])
q("first_last", "how does tca2 finish, whats the very last job", all=["Slide run test"])

# product_tools (5)
q("product_tools", "list all tools for loh3 pls",
  all=["hinge fixture", "arbor press", "washer tweezers", "torque driver", "swing test rig"])
q("product_tools", "what tooling do i need at the bench to build a pca8",
  all=["arm nest", "arbor press", "bracket jig", "riveting machine", "torque driver", "label printer",
       "stroke gauge"])
q("product_tools", "tools for the spring hinge sph5",
  all=["hinge fixture", "spring winder", "arbor press", "pin punch", "force gauge"])
q("product_tools", "which tools does the tca2 track arm use, all of them",
  all=["track fixture", "rubber mallet", "arbor press", "torque driver", "grease gun", "label printer",
       "stroke gauge"])
q("product_tools", "got the arbor press already, what other tools does sph5 need",
  all=["hinge fixture", "spring winder", "pin punch", "force gauge"])

# product_parts (4)
q("product_parts", "full parts list for loh3",
  ids=["p10680", "p10681", "p10682", "p10683", "p10684", "p10685", "p10686"])
q("product_parts", "what parts go into one pca8 closer arm",
  ids=["p10687", "p10688", "p10689", "p10690", "p10691", "p10692", "p10693", "p10682", "p10694"])
q("product_parts", "sph5 bom? need every part no.",
  ids=["p10695", "p10696", "p10681", "p10684", "p10697", "p10685"])
q("product_parts", "which components do i pick for tca2",
  ids=["p10698", "p10692", "p10699", "p10690", "p10693", "p10694"])

# before_after (7)
q("before_after", "on loh3 what has to be done before we can join the door leaf",
  all=["Press bushings", "Fit thrust washer"], none=["Drive hinge pin", "Screw end caps", "Swing test"])
q("before_after", "loh3 pin is driven, whats next",
  all=["Screw end caps"], none=["Clamp frame leaf", "Fit thrust washer", "Press bushings"])
q("before_after", "pca8 op 60 needs what finished first",
  all=["Rivet forearm", "Mount slide shoe"], none=["Apply label", "Stroke check"])
q("before_after", "everything that must be done before mount slide shoe on pca8, all the way back",
  all=["Fit shoe bracket", "Load main arm"], none=["Press arm bushing", "Rivet forearm", "Tighten pivot screw"])
q("before_after", "sph5 can i put the end caps on before winding the spring", yes=False)
q("before_after", "on the sph5 what follows right after pressing the bushings in",
  all=["Insert hinge pin"], none=["Clamp hinge leaf"])
q("before_after", "tca2 whats the step before grease track",
  all=["Mount forearm"], none=["Apply label", "Slide run test"])

# times (7)
q("times", "how long is step 6 on loh3", pattern=r"\b90\b|\b1\.5\s*min")
q("times", "total build time loh3?", pattern=r"\b410\b|\b6\s*min\w*,?\s*(and\s*)?50\s*s")
q("times", "pca8 op 30 time", pattern=r"\b40(\.0)?\s*s")
q("times", "whole pca8 arm, how many sec all steps together", pattern=r"\b255\b")
q("times", "tca2 fitting the end stops takes how long", pattern=r"\b60(\.0)?\s*s|\b1\s*min")
q("times", "sum of all tca2 step times", pattern=r"\b295\b|\b4\s*min\w*,?\s*(and\s*)?55\s*s")
q("times", "duration of the swing test on the lift off hinge", pattern=r"\b120\b|\b2\s*min")

# counts (6)
q("counts", "how many ops does pca8 have", pattern=r"\b8\b|\beight\b")
q("counts", "number of steps sph5", pattern=r"\b7\b|\bseven\b")
q("counts", "how many diffrent tools on tca2", pattern=r"\b7\b|\bseven\b")
q("counts", "loh3 how many distinct tools", pattern=r"\b5\b|\bfive\b")
q("counts", "how many different part numbers in the pca8", pattern=r"\b9\b|\bnine\b")
q("counts", "count of distinct parts for sph5", pattern=r"\b6\b|\bsix\b")

# products_using (6)
q("products_using", "which products need the arbor press", pattern=products("LOH3", "PCA8", "SPH5", "TCA2"))
q("products_using", "what do we build with the torque driver", pattern=products("LOH3", "PCA8", "TCA2"),
  none=["SPH5"])
q("products_using", "hinge fixture is used on which products", pattern=products("LOH3", "SPH5"),
  none=["PCA8", "TCA2"])
q("products_using", "stroke gauge - which products", pattern=products("PCA8", "TCA2"), none=["LOH3", "SPH5"])
q("products_using", "who uses the thrust washer", pattern=products("LOH3", "PCA8"), none=["SPH5", "TCA2"])
q("products_using", "p10693 goes in which products", pattern=products("PCA8", "TCA2"), none=["LOH3", "SPH5"])

# loose_step (6)
q("loose_step", "loh3 the bit where the pin gets pushed thru all 3 knuckles, what tool", all=["arbor press"])
q("loose_step", "pca8 the step where the two rivets go in, how long", pattern=r"\b55\b")
q("loose_step", "sph5 which step is it where you turn the adjuster 4 clicks", all=["Wind spring"])
q("loose_step", "what tool when the spring gets slid into the barrel on sph5", all=["spring winder"])
q("loose_step", "pca8 when the shoe goes onto the bracket pin which tool", all=["bracket jig"])
q("loose_step", "tca2 knocking the shoe into the track from the left end, tool?", all=["rubber mallet"])

# part_ref (5)
q("part_ref", "what is p10686 for", all=["set screw"])
q("part_ref", "how many p10691 per pca8", pattern=r"\b2\b|\btwo\b")
q("part_ref", "p10699 what part is that", all=["end stop"])
q("part_ref", "which step uses p10697", all=["Wind spring"])
q("part_ref", "qty of p10681 in one loh3", pattern=r"\b2\b|\btwo\b")

# refuse (8): nothing in the documents answers these
q("refuse", "how long does the wind spring step take on sph5", refuse=True)
q("refuse", "total cycle time for the sph5", refuse=True)
q("refuse", "what torque for the set screws on loh3", refuse=True)
q("refuse", "who supplies the torsion spring", refuse=True)
q("refuse", "what grease type do we use on tca2", refuse=True)
q("refuse", "first step of the floor spring fs4", refuse=True)
q("refuse", "how many loh3 do we make per shift", refuse=True)
q("refuse", "press force for the bushings on loh3?", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for item in Q:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
    print(len(Q), "questions")
