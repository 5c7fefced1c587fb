"""The interpretive program of test_program.py, in the form both the flight-interpreter harness
and the project rope take: source lines, erasable cells and their initial words."""

# words of exact binary fractions (REF §1: a DP is hi*2^-14 + lo*2^-28)
Q = 0o10000      # 1/4
E = 0o4000       # 1/8
H = 0o20000      # 1/2
NQ = 0o67777     # -1/4 (with a -0 low word)
NH = 0o57777     # -1/2
N0 = 0o77777

CELLS = {
    0o1200: [Q, 0, E, 0, H, 0],                       # VA = (1/4, 1/8, 1/2)
    0o1206: [H, 0, Q, 0, NQ, N0],                     # VB = (1/2, 1/4, -1/4)
    0o1214: [0o6000, 0, Q, 0, 0, 0],                  # VU = (3/16, 1/4, 0)
    0o1222: [H, 0, 0, 0, 0, 0,                        # MAT = diag(1/2, 1/4, -1/2)
             0, 0, Q, 0, 0, 0,
             0, 0, 0, 0, NH, N0],
}
SYMBOLS = {"VA": 0o1200, "VB": 0o1206, "VU": 0o1214, "MAT": 0o1222, "VC": 0o1250,
           "VM": 0o1256, "DOTAB": 0o1264, "VUN": 0o1266, "ABU": 0o1274}
LINES = [
    "VLOAD VXV", "VA", "VB",          # VC := VA x VB
    "STOVL VC", "VA",
    "MXV", "MAT",                     # VM := MAT VA
    "STOVL VM", "VA",
    "DOT", "VB",                      # DOTAB := VA . VB
    "STOVL DOTAB", "VU",
    "UNIT", "STORE VUN",              # VUN := VU / (2 |VU|), LVSQUARE, LV
    "VLOAD ABVAL", "VU",              # ABU := |VU|
    "STORE ABU",
]
READ = {"VC": (0o1250, 6), "VM": (0o1256, 6), "DOTAB": (0o1264, 2), "VUN": (0o1266, 6),
        "ABU": (0o1274, 2)}
