"""Alarms, aborts and restarts (REF §8; Luminary099 ALARM_AND_ABORT.agc and
FRESH_START_AND_RESTART.agc): FAILREG and the PROG lamp, the cold start (1107 and a fresh
start), a GOJAM in the middle of a protected job restarting it from its phase, BAILOUT's
software restart of the active groups (the Apollo 11 1202 behaviour), POODOO to P00."""

from agc import layout as Lay
from agc.devices.dsky import decode_relay_rows
from agc.sched import cells as C
from agc.system import LGC

from .rope import build, log, restart_table
from .test_executive import CONSTS, entry


def display(lgc):
    return decode_relay_rows(lgc.machine.relay_rows(), lgc.read_channel(0o11), lgc.mct)


def test_cold_start_is_alarm_1107_a_fresh_start_and_p00():
    # all-zero erasable: -PHASEn is not NOT PHASEn, so GOPROG alarms 1107 and fresh-starts
    lgc = LGC.system()
    lgc.run(seconds=2.0)
    assert [lgc.read("FAILREG", i) for i in range(3)] == [0o1107, 0, 0]
    d = display(lgc)
    assert d.prog == "00" and "PROG" in d.lamps
    assert lgc.read("MODREG") == 0
    assert lgc.read("REDOCTR") == 0  # the fresh start cleared it
    for g in range(1, 7):  # every group inactive: (-0, +0)
        assert lgc.read("PHASE1", 2 * (g - 1)) == 0
        assert lgc.read("-PHASE1", 2 * (g - 1)) == 0o77777


def test_fourth_alarm_sets_bit_15_of_failreg_plus_2():
    body = entry("@MAINJOB\tTC\tALARM", "OCT\t101", "TC\tALARM", "OCT\t102",
                 "TC\tALARM", "OCT\t103", "TC\tALARM", "OCT\t104",
                 "CAF\tK1", "TC\tLOGIT", "TC\tNEWPHASE", "OCT\t1000", "TC\tENDOFJOB")
    lgc = build(restart_table("1, 20000, MAINJOB") + "\t\tSETLOC\t5100\n" + body + CONSTS,
                groups={1: 1})
    lgc.run(seconds=0.5)
    assert log(lgc) == [1]  # ALARM returns to the caller
    assert [lgc.read("FAILREG", i) for i in range(3)] == [0o101, 0o102, 0o104 | 0o40000]
    assert "PROG" in display(lgc).lamps


SPINNER = ("@SPIN\t\tCCS\tCNT", "TCF\tSPIN2", "TCF\tSPUN", "TCF\tSPUN", "TCF\tSPUN",
           "@SPIN2\t\tTS\tCNT", "CCS\tNEWJOB", "TC\tCHANG1", "TCF\tSPIN", "@SPUN\t\tTC\tQ")


def test_gojam_in_a_protected_job_restarts_it_from_its_phase():
    # MAINJOB is group 1's phase 1: after a hardware restart in its middle it starts again;
    # the unprotected low job it had entered is gone.
    body = entry("@MAINJOB\tCAF\tK1", "TC\tLOGIT", "CAF\tPRIO10", "TC\tNOVAC", "2CADR\tLOWJOB",
                 "RELINT", "CAF\tLOOPS", "TS\tCNT", "TC\tSPIN", "CAF\tK2", "TC\tLOGIT",
                 "TC\tNEWPHASE", "OCT\t1000", "TC\tENDOFJOB",
                 "@LOWJOB\t\tCAF\tK3", "TC\tLOGIT", "TC\tENDOFJOB", *SPINNER,
                 "@LOOPS\t\tDEC\t8000")
    lgc = build(restart_table("1, 20000, MAINJOB") + "\t\tSETLOC\t5100\n" + body + CONSTS,
                groups={1: 1})
    lgc.run(seconds=0.2)
    assert log(lgc) == [1]
    assert lgc.read("CNT") > 0                      # still spinning
    lgc.machine.gojam()
    lgc.run(seconds=3.0)
    assert log(lgc) == [1, 1, 2, 3]                 # restarted; the low job was entered again
    assert lgc.read("REDOCTR") == 2                 # power-up + the GOJAM
    assert lgc.machine.st[Lay.S_RESTART_LAMP] == 1  # the DSKY RESTART lamp
    assert lgc.read("PHASE1") == 0


def test_bailout_restarts_the_active_groups():
    # Apollo 11: a 1202 dropped every job and restarted the protected ones, and the landing
    # went on.  Here the protected job runs out of VAC areas on its first run.
    body = entry("@MAINJOB\tINCR\tRUNS", "CA\tRUNS", "TC\tLOGIT",
                 "CS\tRUNS", "AD\tK1", "EXTEND", "BZF\tFIRST",
                 "TC\tNEWPHASE", "OCT\t1000", "TC\tENDOFJOB",
                 "@FIRST\t\tCAF\tPRIO10", "TC\tFINDVAC", "2CADR\tLOWJOB",
                 "CAF\tPRIO10", "TC\tFINDVAC", "2CADR\tLOWJOB",
                 "CAF\tPRIO10", "TC\tFINDVAC", "2CADR\tLOWJOB",
                 "CAF\tPRIO10", "TC\tFINDVAC", "2CADR\tLOWJOB",
                 "CAF\tPRIO10", "TC\tFINDVAC", "2CADR\tLOWJOB",
                 "CAF\tPRIO10", "TC\tFINDVAC", "2CADR\tLOWJOB",
                 "TC\tENDOFJOB",
                 "@LOWJOB\t\tCAF\tK3", "TC\tLOGIT", "TC\tENDOFJOB")
    lgc = build(restart_table("1, 30000, MAINJOB") + "\t\tSETLOC\t1150\nRUNS\t\tERASE\n"
                "\t\tSETLOC\t5100\n" + body + CONSTS, groups={1: 1})
    lgc.run(seconds=1.0)
    assert lgc.read("FAILREG") == 0o1201
    assert log(lgc) == [1, 2]       # the five low jobs were dropped; MAINJOB ran again
    assert lgc.read("REDOCTR") == 1  # the power-up restart; ENEMA does not count
    assert lgc.read("PHASE1") == 0


def test_poodoo_stops_every_group_and_goes_to_p00():
    body = entry("@MAINJOB\tCAF\tK1", "TC\tLOGIT", "TC\tPOODOO", "OCT\t1410",
                 "CAF\tK2", "TC\tLOGIT", "TC\tENDOFJOB")
    lgc = build(restart_table("1, 20000, MAINJOB") + "\t\tSETLOC\t5100\n" + body + CONSTS,
                groups={1: 1})
    lgc.run(seconds=1.5)
    assert log(lgc) == [1]
    assert lgc.read("FAILREG") == 0o1410
    assert lgc.read("PHASE1") == 0 and lgc.read("-PHASE1") == 0o77777
    d = display(lgc)
    assert d.prog == "00" and "PROG" in d.lamps


def test_bad_phase_pair_is_1107():
    lgc = build(restart_table("1, 20000, MAINJOB") + "\t\tSETLOC\t5100\n" +
                entry("@MAINJOB\tTC\tENDOFJOB") + CONSTS, groups={1: 1})
    lgc.machine.mem[C.PHASES + 2] = 5         # -PHASE2 = 5 but PHASE2 = 0
    lgc.run(seconds=0.5)
    assert lgc.read("FAILREG") == 0o1107
    assert lgc.read("PHASE1") == 0            # a fresh start: group 1 not restarted either


def test_gojam_in_a_protected_interpretive_job_restarts_it():
    # an interpretive job (FINDVAC, VAC area) in restart group 1: a long loop of DMPs; a GOJAM
    # in its middle drops it with its VAC area and core set, and the restart runs it again
    # from the start, to the end
    body = entry("@MAINJOB\tCAF\tK1", "TC\tLOGIT", "TC\tINTPRET", "AXT,1\tSSP", "1000D", "S1",
                 "1", "DLOAD", "HALF",
                 # DMP alone in its word, so DANZIG polls NEWJOB every pass (a loop of
                 # "DMP TIX" pairs never would, and the Night Watchman would restart it)
                 "@ILOOP\t\tDMP", "HALF", "TIX,1", "ILOOP", "STORE\tPROD", "EXIT",
                 "CAF\tK2", "TC\tLOGIT", "TC\tNEWPHASE", "OCT\t1000", "TC\tENDOFJOB",
                 "@HALF\t\t2DEC\t.5")
    lgc = build(restart_table("2, 20000, MAINJOB") + "\t\tSETLOC\t1150\nPROD\t\tERASE\t+1\n"
                "\t\tSETLOC\t5100\n" + body + CONSTS, groups={1: 1})
    lgc.run(seconds=1.0)
    assert log(lgc) == [1]                      # 1000 passes take about 2.4 s
    assert lgc.os.interp.ops_done > 500
    lgc.machine.gojam()
    lgc.run(seconds=1.0)
    assert log(lgc) == [1, 1]                   # restarted from its phase's entry
    lgc.run(seconds=5.0)
    assert log(lgc) == [1, 1, 2]
    assert lgc.read("PROD") == 0 and lgc.read("PROD", 1) == 0   # 1/2^1001 underflows to 0
    assert lgc.read("VAC1USE") == 0o400         # its VAC area free again
    assert lgc.read("REDOCTR") == 2


def test_interpretive_loop_that_never_polls_newjob_trips_the_night_watchman():
    # REF §5/§8: the Night Watchman restarts the machine when NEWJOB is not read for 0.64 s.
    # DANZIG reads it only when no right-hand op is pending, and a taken branch re-enters at
    # INTPRET +3 without reading it: a loop of "DMP TIX" pairs never does (as on the real
    # interpreter), so a long one ends in a hardware restart.
    body = entry("@MAINJOB\tTC\tINTPRET", "AXT,1\tSSP", "3000D", "S1", "1", "DLOAD", "HALF",
                 "@ILOOP\t\tDMP\tTIX,1", "HALF", "ILOOP", "EXIT", "TC\tENDOFJOB",
                 "@HALF\t\t2DEC\t.5")
    lgc = build(restart_table("2, 20000, MAINJOB") + "\t\tSETLOC\t5100\n" + body + CONSTS,
                groups={1: 1})
    lgc.run(seconds=1.5)
    assert lgc.read_channel(0o77) & Lay.CH77_NIGHT_WATCHMAN
    assert lgc.read("REDOCTR") >= 2
