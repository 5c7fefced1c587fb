"""The native Waitlist (REF §8; Luminary099 WAITLIST.agc): the list encoding (TIME3, LST1,
LST2), task order, FIXDELAY, overflow (1203) and dt <= 0 (1204)."""

from agc import layout as Lay
from agc.sched import cells as C
from agc.word import from_int

from .rope import build, log, restart_table
from .test_executive import CONSTS, entry


def prog(body):
    return restart_table("1, 20000, MAINJOB") + "\t\tSETLOC\t5100\n" + body + CONSTS + \
        "K10\t\tDEC\t10\nK20\t\tDEC\t20\nK30\t\tDEC\t30\nKM1\t\tDEC\t-1\n"


def booted():
    lgc = build(prog(entry("@MAINJOB\tTC\tENDOFJOB")), groups={1: 1})
    lgc.run(seconds=0.05)
    return lgc


def _word(lgc, addr):
    return int(lgc.machine.mem[addr]) & 0o77777


def test_list_encoding_matches_the_reference_formulas():
    # REF §8: TIME3 = 16384 - (T1 - now); LST1 = -(T(k+1) - T(k)) + 1; empty slots NEG1/2.
    lgc = booted()
    wl = lgc.os.waitlist
    wl.clear()
    end = lgc.symbols["SVCT3"]
    assert _word(lgc, Lay.TIME3) == 16384 - 8192
    assert [_word(lgc, C.LST1 + i) for i in range(8)] == [0o60000] * 8   # -(8192) + 1
    wl._insert(100, 0o5101, 0o30, None)            # X at now + 100 cs: the new first task
    assert _word(lgc, Lay.TIME3) == 16384 - 100
    assert _word(lgc, C.LST1) == (~(8192 - 100 - 1)) & 0o77777          # -(8192-100) + 1
    assert _word(lgc, C.LST2) == 0o5101 and _word(lgc, C.LST2 + 1) == 0o30
    assert [_word(lgc, C.LST2 + 2 * i) for i in range(1, 9)] == [end] * 8
    wl._insert(100, 0o5102, 0, None)               # Y at the same time: after X
    assert _word(lgc, Lay.TIME3) == 16384 - 100
    assert _word(lgc, C.LST1) == 1                 # -(100 - 100) + 1
    assert _word(lgc, C.LST1 + 1) == (~(8192 - 100 - 1)) & 0o77777
    assert [_word(lgc, C.LST2 + 2 * i) for i in range(3)] == [0o5101, 0o5102, end]
    wl._insert(50, 0o5103, 0, None)                # Z before both
    assert _word(lgc, Lay.TIME3) == 16384 - 50
    assert _word(lgc, C.LST1) == from_int(-(100 - 50) + 1)
    assert [_word(lgc, C.LST2 + 2 * i) for i in range(4)] == [0o5103, 0o5101, 0o5102, end]


TASKS = entry("@TASKA\t\tCAF\tK1", "TC\tLOGIT", "TC\tTASKOVER",
              "@TASKB\t\tCAF\tK2", "TC\tLOGIT", "TC\tTASKOVER",
              "@TASKC\t\tCAF\tK3", "TC\tLOGIT", "TC\tTASKOVER",
              "@TASKD\t\tCAF\tK4", "TC\tLOGIT", "TC\tTASKOVER")


def test_tasks_run_in_time_order_first_come_first_served():
    body = entry("@MAINJOB\tCAF\tK30", "TC\tWAITLIST", "2CADR\tTASKA",
                 "CAF\tK10", "TC\tWAITLIST", "2CADR\tTASKB",
                 "CAF\tK20", "TC\tWAITLIST", "2CADR\tTASKC",
                 "CAF\tK10", "TC\tWAITLIST", "2CADR\tTASKD",
                 "RELINT", "TC\tENDOFJOB") + TASKS
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.05)
    assert log(lgc) == []
    lgc.run(seconds=0.5)
    assert log(lgc) == [2, 4, 3, 1]


def test_fixdelay_resumes_the_task_later():
    body = entry("@MAINJOB\tCAF\tK10", "TC\tWAITLIST", "2CADR\tTASKF", "RELINT", "TC\tENDOFJOB",
                 "@TASKF\t\tCAF\tK1", "TC\tLOGIT", "TC\tFIXDELAY", "DEC\t20",
                 "CAF\tK2", "TC\tLOGIT", "TC\tTASKOVER")
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.15)   # TASKF at ~0.1 s logs 1, then waits 0.2 s
    assert log(lgc) == [1]
    lgc.run(seconds=0.1)
    assert log(lgc) == [1]
    lgc.run(seconds=0.1)
    assert log(lgc) == [1, 2]


def _many(n):
    lines = ["@MAINJOB\tTC\tNEWPHASE", "OCT\t1000"]
    for _ in range(n):
        lines += ["CAF\tK10", "TC\tWAITLIST", "2CADR\tTASKA"]
    lines += ["RELINT", "CAF\tK6", "TC\tLOGIT", "TC\tENDOFJOB"]
    return entry(*lines) + TASKS


def test_nine_tasks_fit_a_tenth_is_alarm_1203():
    lgc = build(prog(_many(9)), groups={1: 1})
    lgc.run(seconds=0.5)
    assert lgc.read("FAILREG") == 0
    assert log(lgc) == [6] + [1] * 9
    lgc = build(prog(_many(10)), groups={1: 1})
    lgc.run(seconds=0.5)
    assert lgc.read("FAILREG") == 0o1203
    assert any(w == "software restart" for _, w, _c in lgc.os.restarts.log)


def test_dt_not_positive_is_alarm_1204_and_p00():
    body = entry("@MAINJOB\tCAF\tKM1", "TC\tWAITLIST", "2CADR\tTASKA", "RELINT",
                 "TC\tENDOFJOB") + TASKS
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.3)
    assert lgc.read("FAILREG") == 0o1204
    assert lgc.read("MODREG") == 0        # POODOO: the abort goes to P00
    assert log(lgc) == []
