import json
Q=[]
def q(c,text,**e): Q.append({"category":c,"question":text,"expect":e})
PLK3_T=["tweezers","arbor press","shackle jig","pin punch","key cycling rig"]
LSW2_T=["assembly pliers","spring hook","snap-in fixture","electric screwdriver","continuity tester"]
PNC8_T=["parts washer","seal installation cone","rod vice","torque wrench","arbor press","barrel fixture","leak tester"]
PGA6_T=["soldering station","electric screwdriver","tweezers","pointer press","calibration bench","bayonet ring tool"]
PLK3_P=[f"p{n}" for n in range(2601,2611)]
LSW2_P=["p2621","p2622","p2623","p2624","p2625","p2626","p2627","p2628"]
PNC8_P=[f"p{n}" for n in range(2641,2652)]
PGA6_P=[f"p{n}" for n in range(2661,2671)]+["p2625"]
# first_last
q("first_last","what do you do first on the padlock plk3",all=["Insert pin tumblers"])
q("first_last","plk3 last work step?",all=["Key function test"])
q("first_last","how does lsw2 start",all=["Insert rocker pivot"])
q("first_last","which operation finishes the light switch",all=["Continuity test"])
q("first_last","first op on pnc8",all=["Wash components"])
q("first_last","What's the final operation for the pneumatic cylinder PNC8?",all=["Leak test"])
q("first_last","pga6 - opening step",all=["Solder Bourdon tube"])
q("first_last","how does the pressure gauge end",all=["Close case"])
# product_tools
q("product_tools","which tools does plk3 need",all=PLK3_T)
q("product_tools","list all the tooling for lsw2",all=LSW2_T)
q("product_tools","What tools are required to build the pneumatic cylinder PNC8?",all=PNC8_T)
q("product_tools","pga6 tools, all of them",all=PGA6_T)
q("product_tools","what tooling and fixtures do i need on the bench for the padlock",all=PLK3_T)
# product_parts
q("product_parts","what parts go into plk3",ids=PLK3_P)
q("product_parts","component list for the light switch lsw2",ids=LSW2_P)
q("product_parts","all items needed for pnc8",ids=PNC8_P)
q("product_parts","Which parts does the pressure gauge PGA6 consist of?",ids=PGA6_P)
# before_after
q("before_after","what comes right before step 5 on plk3",all=["Press in cylinder plug","Insert locking balls"],none=["Fit tumbler springs"])
q("before_after","everything that must be finished before plk3 step 5",all=["Insert pin tumblers","Fit tumbler springs","Press in cylinder plug","Insert locking balls"],none=["Stake retaining pin","Fit bottom cover"])
q("before_after","next step after fit shackle on the padlock",all=["Stake retaining pin"],none=["Fit bottom cover","Key function test"])
q("before_after","lsw2: which steps all have to be done before mount rocker",all=["Insert rocker pivot","Fit contact bridge","Place return spring"],none=["Screw terminals","Fit cover frame"])
q("before_after","what comes immediately after step 1 on lsw2",all=["Fit contact bridge","Place return spring"],none=["Mount rocker","Screw terminals"])
q("before_after","pnc8 op 80 - its direct predecessors?",all=["Fit rod wiper","Insert piston assembly"],none=["Press rod bushing","Tighten piston nut"])
q("before_after","on pnc8, everything that comes after press rod bushing, all the way to the end",all=["Fit rod wiper","Mount front cap","Fit tie rods","Leak test"],none=["Insert piston assembly","Press piston seal","Tighten piston nut"])
q("before_after","on pga6 what is done just before fit dial",all=["Hook in link"],none=["Mount movement","Solder Bourdon tube"])
# times
q("times","how long does step 3 take on plk3",all=["50 s"])
q("times","time for the key function test, padlock",all=["90 s"])
q("times","plk3 total assembly time",all=["375 s"])
q("times","how many seconds is the return spring step on lsw2",all=["15 s"])
q("times","lsw2 the 5th task - duration?",all=["60 s"])
q("times","total time to build one lsw2",all=["215 s"])
q("times","op 50 pnc8 how long",all=["45 s"])
q("times","how long for fitting the tie rods on the pneumatic cylinder",all=["90 s"])
q("times","sum of all step times for pnc8",all=["470 s"])
# counts
q("counts","how many steps does plk3 have",pattern=r"\b8 (work )?(steps|operations)\b")
q("counts","number of distinct parts on the padlock",pattern=r"\b10 (different |distinct |unique )?(parts|part numbers|components)\b")
q("counts","how many tools for lsw2",pattern=r"\b5 (different |distinct )?(tools)\b")
q("counts","how many operations in pnc8",pattern=r"\b10 (work )?(steps|operations)\b")
q("counts","pnc8 how many different parts",pattern=r"\b11 (different |distinct |unique )?(parts|part numbers|components)\b")
q("counts","count of tools on pga6",pattern=r"\b6 (different |distinct )?(tools)\b")
# products_using
q("products_using","which products use the arbor press",all=["PLK3","PNC8"],none=["LSW2","PGA6"])
q("products_using","which products are assembled with tweezers",all=["PLK3","PGA6"],none=["LSW2","PNC8"])
q("products_using","electric screwdriver - which products",all=["LSW2","PGA6"],none=["PLK3","PNC8"])
q("products_using","which products need part p2625",all=["LSW2","PGA6"],none=["PLK3","PNC8"])
q("products_using","does the light switch use a torque wrench?",yes=False)
q("products_using","is the arbor press used on the pneumatic cylinder",yes=True)
q("products_using","do we need the soldering station for plk3",yes=False)
q("products_using","is p2625 used in pga6",yes=True)
# loose_step
q("loose_step","which parts go in when the tumbler springs are fitted on plk3",ids=["p2603"])
q("loose_step","what tool for staking the retaining pin on the padlock",all=["pin punch"])
q("loose_step","the shackle step on the padlock - which components",ids=["p2606","p2607"])
q("loose_step","lsw2 terminal screwing, which tool",all=["electric screwdriver"])
q("loose_step","pnc8: what tooling is used to press the seal onto the piston",all=["seal installation cone"])
q("loose_step","parts used when closing the case of the gauge",ids=["p2668","p2669","p2670"])
# part_ref
q("part_ref","part p2605",all=["locking ball","PLK3"])
q("part_ref","what is p2646",all=["guide bushing"])
q("part_ref","where does p2625 go",all=["LSW2","PGA6"])
q("part_ref","which step uses part p2667",all=["PGA6"],pattern=r"(step 5|press on pointer)")
q("part_ref","p2648 - what is it and where is it fitted",all=["barrel","PNC8"])
q("part_ref","what step is item p2628 in",all=["LSW2"],pattern=r"(step 6|fit cover frame)")
# refuse
q("refuse","what torque for the piston nut on pnc8",refuse=True)
q("refuse","what colour is the padlock body",refuse=True)
q("refuse","who is the supplier of the tumbler springs",refuse=True)
q("refuse","how much does a light switch lsw2 cost",refuse=True)
q("refuse","which operator runs the leak test on pnc8",refuse=True)
q("refuse","list the steps of the water meter WMT4",refuse=True)
q("refuse","how long does step 12 take on plk3",refuse=True)
q("refuse","what grease is used on the pnc8 piston seal",refuse=True)
q("refuse","which solder alloy for the bourdon tube on pga6",refuse=True)
import re, collections
for x in Q:
    if x["category"]=="refuse": assert not re.search(r"\bp\d{2,}\b",x["question"],re.I), x
with open(__import__("pathlib").Path(__file__).with_name("questions.jsonl"),"w") as f:
    for x in Q: f.write(json.dumps(x)+"\n")
print(len(Q), dict(collections.Counter(x["category"] for x in Q)))
