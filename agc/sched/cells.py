"""Erasable cells of the Executive, the Waitlist, restarts and alarms, at their Luminary099
addresses (REF §8), so snapshots and tools read the operating layer where the flight ropes keep
it.  The project rope (programs/system/erasable.agc) reserves the same cells.
"""

from ..interp.cells import (  # noqa: F401  (re-exported: one table of the job cells)
    BANKSET, CORE_SET_0, CORE_SET_WORDS, CORE_SETS, FAILREG, FIXLOC, LOC, MODE, MPAC, NEWJOB,
    FLAGWORDS, OVFIND, PRIORITY, PUSHLOC, STATE, VAC1USE, VAC_AREAS, VAC_WORDS,
)

# --- Executive ------------------------------------------------------------------------------
EXECTEM1, EXECTEM2 = 0o61, 0o62
NEWPRIO, LOCCTR, NEWLOC = 0o63, 0o64, 0o65   # NEWLOC, NEWLOC +1: the new job's 2CADR
BUF = 0o130                                  # 3 words (EJSCAN's scratch)
FAKEPRET = MPAC - 36                         # the "VAC address" of a NOVAC job: QPRET = MPAC +6
# offsets inside a core set
CS_MODE, CS_LOC, CS_BANKSET, CS_PUSHLOC, CS_PRIORITY = 7, 8, 9, 10, 11
NEG0 = 0o77777

# --- Waitlist -------------------------------------------------------------------------------
LST1 = 0o1400      # E3,1400: 8 time deltas -(T(k+1) - T(k)) + 1
LST2 = 0o1410      # E3,1410: 9 task 2CADRs
WAIT_TASKS = 9
RUPTAGN = 0o734    # +1: another task is due now; -0: none
BANKRUPT = 0o16    # BBANK (with the superbank bits) of the interrupted program
NEG1_2 = 0o57777   # NEG1/2 (-8192): an empty slot 81.93 s after the one before
LONGCADR, LONGTIME, LONGEXIT = 0o1147, 0o1153, 0o1434

# --- restarts and alarms --------------------------------------------------------------------
PHASES = 0o752     # -PHASEn at 0752 + 2(n-1), PHASEn right after; 6 groups
RESTART_GROUPS = 6
REDOCTR = 0o320    # restarts since the last fresh start
RSBBQ = 0o1432     # Q and BBANK at the last hardware restart
MODREG = 0o1011    # major mode (-0: none)
DSPTAB = 0o1023    # 12 words: relay words for rows 11..1, then the lamp word (+11D)
DSPTAB_WORDS = 12
PROG_LAMP = 0o400  # DSPTAB +11D bit 9; bit 15 marks the lamp word as to be sent
