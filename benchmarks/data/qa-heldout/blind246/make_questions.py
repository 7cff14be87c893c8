"""Write questions.jsonl for held-out set blind246 (docs: prv1.md, data_valve.txt; written blind)."""
import json
from pathlib import Path

def allof(*cns):
    return "(?s)" + "".join(rf"(?=.*\b{c}\b)" for c in cns)

Q = [
 # first_last
 ("first_last", "Which operation opens the assembly sequence of check valve cn5?", {"all": ["Install valve core"]}),
 ("first_last", "For the audit record, please state the final operation performed on cn7.", {"all": ["Install valve sleeve"]}),
 ("first_last", "What is the very last thing done when building the relief valve cn9?", {"all": ["Install lock nut"]}),
 ("first_last", "Identify the initial work step on cn14.", {"all": ["Install spring"], "none": ["Install pin"]}),
 ("first_last", "cn8 - which operation closes out the build?", {"all": ["Install valve seat"]}),
 ("first_last", "Please confirm the concluding operation of check valve cn18.", {"all": ["Apply torque"]}),
 # product_tools
 ("product_tools", "List every tool required to assemble the pressure reducing valve prv1.", {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
 ("product_tools", "Which tools does the cn7 work instruction call for, in full?", {"all": ["O-ring installation tool", "general tool", "pressing tool"], "none": ["thread tightening tool"]}),
 ("product_tools", "Provide the complete tool list for cn12.", {"all": ["O-ring tool", "general tool", "thread tool"], "none": ["thread tightening tool", "pressing tool"]}),
 ("product_tools", "What tooling must be available at the station building cn14?", {"all": ["general tool", "pressing tool"], "none": ["O-ring", "thread"]}),
 ("product_tools", "Enumerate all tools used across the cn1 assembly process.", {"all": ["O-ring tool", "general tool", "thread tightening tool", "O-ring installation tool"], "none": ["pressing tool"]}),
 # product_parts
 ("product_parts", "Please give the complete list of part numbers consumed in building prv1.", {"ids": ["p201", "p202", "p203", "p204", "p205", "p206", "p207", "p208", "p209", "p210", "p211", "p212"]}),
 ("product_parts", "Which parts go into check valve cn5? I need all of them.", {"ids": ["p118", "p122", "p116", "p120", "p178"]}),
 ("product_parts", "State every component part number that appears in the cn7 bill of materials.", {"ids": ["p93", "p152", "p147", "p129", "p101"]}),
 ("product_parts", "For cn18, what is the full set of parts used?", {"ids": ["p94", "p148", "p92", "p95", "p100", "p146"]}),
 # before_after
 ("before_after", "On prv1, which operations must be finished immediately before the spring assembly is installed (op 50)?", {"all": ["Install diaphragm", "Install spring seat"], "none": ["Press-fit valve seat", "Pre-tighten bonnet", "Install seat O-ring"]}),
 ("before_after", "Please list all operations of prv1 that have to be complete, directly or indirectly, before the diaphragm can be installed.", {"all": ["Tighten lock nut", "Install stem assembly", "Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"], "none": ["Install seat O-ring", "Press-fit valve seat", "Install spring seat", "Pre-tighten bonnet"]}),
 ("before_after", "Which prv1 operations directly follow once the spring assembly has been put in place?", {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install diaphragm"]}),
 ("before_after", "Please confirm that on prv1 the valve seat press-fit may only start after the seat O-ring has been installed.", {"yes": True}),
 ("before_after", "Confirm whether installing the spring seat on prv1 (op 40) depends on the diaphragm having been installed first.", {"yes": False}),
 ("before_after", "What has to happen right before the valve stem is inserted into the valve core on prv1?", {"all": ["Install stem O-ring"], "none": ["Press-fit guide bushing", "Install seat O-ring", "Tighten lock nut"]}),
 ("before_after", "In the cn7 sequence, which operation comes next after the valve core is installed?", {"all": ["Install valve seat"], "none": ["Install valve sleeve", "Install O-ring"]}),
 # times (prv1 only: the valve document states no times)
 ("times", "What is the standard time for op 90 on prv1?", {"pattern": r"\b138\b"}),
 ("times", "How many seconds are allotted to tightening the lock nut on prv1?", {"pattern": r"\b58\b"}),
 ("times", "Please state the duration of step 11 of the prv1 process.", {"pattern": r"\b147\b"}),
 ("times", "What is the total assembly time of the pressure reducing valve prv1, summing all operations?", {"pattern": r"\b1135\b|18[.,]9"}),
 ("times", "How long does the bonnet pre-tightening take on prv1?", {"pattern": r"\b67\b"}),
 ("times", "Time required for pressing the guide bushing into the valve body on prv1?", {"pattern": r"\b102\b"}),
 ("times", "How long is the operation where the spring seat is seated on the pressure spring (prv1)?", {"pattern": r"\b94\b"}),
 # counts
 ("counts", "How many operations make up the prv1 work instruction?", {"pattern": r"\b(12|twelve)\b"}),
 ("counts", "Please confirm the number of process steps for the relief valve cn9.", {"pattern": r"\b(10|ten)\b"}),
 ("counts", "How many steps does cn5 have?", {"pattern": r"\b(4|four)\b"}),
 ("counts", "How many distinct tools are needed for prv1?", {"pattern": r"\b(4|four)\b"}),
 ("counts", "What quantity of set screws is fitted on cn10?", {"pattern": r"\b(2|two)\b"}),
 ("counts", "State the count of operations in the cn16 process.", {"pattern": r"\b(8|eight)\b"}),
 # products_using
 ("products_using", "Which products call for the 'thread tool'?", {"pattern": r"(?s)^(?!.*\b(prv1|cn(1|2|3|4|9|10|11|13|16|17|18|19))\b).*\bcn12\b"}),
 ("products_using", "Please list every product in which O-ring p175 is used.", {"pattern": allof("cn1", "cn9", "cn11", "cn12", "cn13", "cn16")}),
 ("products_using", "In which assemblies does O-ring p178 appear?", {"pattern": allof("cn5", "cn8")}),
 ("products_using", "Which valves use spring p161?", {"pattern": allof("cn14", "cn15")}),
 ("products_using", "Identify all products that consume part p173.", {"pattern": allof("cn9", "cn19")}),
 ("products_using", "Which product uses the valve body p203?", {"pattern": r"\bprv1\b"}),
 # loose_step
 ("loose_step", "On prv1, which operation is the one where the bonnet is brought up to its specified torque?", {"all": ["Apply torque"]}),
 ("loose_step", "prv1: what's the step called where the guide bushing gets pushed into the body?", {"all": ["Press-fit guide bushing"]}),
 ("loose_step", "In cn10, which operation is it where the little pin goes into the side hole of the connecting rod?", {"all": ["Install pin"]}),
 ("loose_step", "On cn9, which step puts the retaining ring into the O-ring groove of the valve seat?", {"all": ["Install retaining ring"]}),
 ("loose_step", "For cn5, which operation is the one where the plug is pressed home on the press-fit tooling?", {"all": ["Press-fit threaded plug"]}),
 ("loose_step", "Which step number of cn10 is the one where 3-5 N-m is applied to the valve core?", {"pattern": r"\b8\b"}),
 # part_ref
 ("part_ref", "What is part p209?", {"all": ["valve stem"]}),
 ("part_ref", "How many of p157 go into cn10?", {"pattern": r"\b(2|two)\b"}),
 ("part_ref", "What component is p204 and where is it used?", {"all": ["diaphragm"], "pattern": r"\bprv1\b"}),
 ("part_ref", "Please identify part p181.", {"all": ["steel ball"]}),
 ("part_ref", "What is p143 for?", {"all": ["conical spring"]}),
 # refuse
 ("refuse", "How long does pressing the valve sleeve into the main valve seat take on cn7?", {"refuse": True}),
 ("refuse", "What is the total assembly time of the relief valve cn9?", {"refuse": True}),
 ("refuse", "What torque value in N-m is specified for the bonnet on prv1?", {"refuse": True}),
 ("refuse", "Who supplies the diaphragm used on prv1?", {"refuse": True}),
 ("refuse", "How many seconds does the apply-torque step of cn1 take?", {"refuse": True}),
 ("refuse", "How many operators are staffed on the prv1 line?", {"refuse": True}),
 ("refuse", "What is the unit cost of the pressure reducing valve?", {"refuse": True}),
 ("refuse", "Which lubricant is applied to the O-rings on cn18?", {"refuse": True}),
]

out = Path(__file__).with_name("questions.jsonl")
with out.open("w") as f:
    for c, q, e in Q:
        f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
print(len(Q))
