"""Erasable cells of the interpreter and the Executive, at their Luminary099 addresses (REF §7, §8).

The project rope reserves the same cells at the same addresses (programs/system), so snapshots,
tools and the flight ropes agree on where a job's state lives.
"""

# --- the running job's core set (core set 0) -------------------------------------------------
MPAC = 0o154       # 7 words
MODE = 0o163       # +1 TP, +0 DP, -1 vector
LOC = 0o164        # address of the interpretive word last fetched
BANKSET = 0o165    # the interpretive program's BBANK
PUSHLOC = 0o166    # push-down pointer (an erasable address)
PRIORITY = 0o167   # priority (bits 14-10) and VAC address (bits 9-1); -0 free, negative asleep
CORE_SET_WORDS = 12
CORE_SETS = 8
CORE_SET_0 = MPAC  # core set k at CORE_SET_0 + 12k (k = 0 the running job)

# --- interpreter work cells ---------------------------------------------------------------------
STATE = 0o74       # flagwords (12 in Luminary099)
FLAGWORDS = 12
INTBIT15 = 0o115   # bit 15 of the program's FBANK, added to indexed fixed addresses
ADDRWD = 0o116     # the operand's 12-bit subaddress
POLISH = 0o117     # the address word of a misc op
FIXLOC = 0o120     # VAC area of the running job
OVFIND = 0o121     # overflow indicator
NEWJOB = 0o67      # Executive: relative core-set address of a waiting higher-priority job

# --- VAC areas (REF §8): VACnUSE then 43 words ----------------------------------------------
VAC_AREAS = 5
VAC_WORDS = 43
VAC1USE = 0o400    # VACnUSE at 0400 + 054*(n-1); VACn at VACnUSE + 1

# --- alarms ---------------------------------------------------------------------------------------
FAILREG = 0o375    # 3 words

# VAC-relative cells
LVSQUARE, LV, X1, X2, S1, S2, QPRET = 34, 36, 38, 39, 40, 41, 42
