"""The native Waitlist (REF §8; Luminary099 WAITLIST.agc): the list encoding (TIME3, LST1,
LST2), task order, FIXDELAY, overflow (1203) and dt <= 0 (1204)."""

from agc import layout as Lay
from agc.sched import cells as C
from agc.word import from_int

from .rope import build, log, restart_table
from .test_executive import CONSTS, entry


def prog(body):
    return restart_table("1, 20000, MAINJOB") + "\t\tSETLOC\t5100\n" + body + CONSTS + \
        "K20\t\tDEC\t20\nK30\t\tDEC\t30\nKM1\t\tDEC\t-1\n"


def booted():
    lgc = build(prog(entry("@MAINJOB\tTC\tENDOFJOB")), groups={1: 1})
    lgc.run(seconds=0.05)
    return lgc


def _word(lgc, addr):
    return int(lgc.machine.mem[addr]) & 0o77777


def test_list_encoding_matches_the_reference_formulas():
    # REF §8: TIME3 = 16384 - (T1 - now); LST1 = -(T(k+1) - T(k)) + 1.  A fresh list, as
    # Luminary099's fresh start leaves it: TIME3 = POSMAX (T1 = now + 1 cs), every slot the
    # empty task 8193 cs after the one before (LST1 = NEG1/2 = 57777).
    lgc = booted()
    wl = lgc.os.waitlist
    wl.clear()
    end = lgc.symbols["SVCT3"]
    lst1 = lambda: [_word(lgc, C.LST1 + i) for i in range(8)]  # noqa: E731
    lst2 = lambda: [_word(lgc, C.LST2 + 2 * i) for i in range(9)]  # noqa: E731
    assert _word(lgc, Lay.TIME3) == 0o37777
    assert lst1() == [0o57777] * 8
    # X 100 cs from now goes after the empty task due at 1 cs: -(100 - 1) + 1, -(8194 - 100) + 1
    wl._insert(100, 0o5101, 0o30, None)
    assert _word(lgc, Lay.TIME3) == 0o37777
    assert lst1() == [from_int(-98), from_int(-8093)] + [0o57777] * 6
    assert lst2() == [end, 0o5101] + [end] * 7 and _word(lgc, C.LST2 + 3) == 0o30
    # Y at the same time goes after X
    wl._insert(100, 0o5102, 0, None)
    assert lst1()[:3] == [from_int(-98), 1, from_int(-8093)]
    assert lst2()[:4] == [end, 0o5101, 0o5102, end]
    # Z at 50 between the first slot and X
    wl._insert(50, 0o5103, 0, None)
    assert lst1()[:4] == [from_int(-48), from_int(-49), 1, from_int(-8093)]
    assert lst2()[:5] == [end, 0o5103, 0o5101, 0o5102, end]
    # a task due before the first becomes the first: TIME3 := 16384 - dt
    lgc.machine.mem[Lay.TIME3] = 16384 - 40   # the first task 40 cs off
    wl._insert(10, 0o5104, 0, None)
    assert _word(lgc, Lay.TIME3) == 16384 - 10
    assert lst1()[0] == from_int(-(40 - 10) + 1)
    assert lst2()[:2] == [0o5104, end]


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
    # from a task 50 ms on: by then the empty-slot task the fresh list has due at 1 cs has run,
    # so all nine slots are free (right after a restart only eight are)
    lines = ["@MAINJOB\tCAF\tK5", "TC\tWAITLIST", "2CADR\tTASKM", "RELINT", "TC\tENDOFJOB",
             "@TASKM\t\tTC\tNEWPHASE", "OCT\t1000"]
    for _ in range(n):
        lines += ["CAF\tK10", "TC\tWAITLIST", "2CADR\tTASKA"]
    lines += ["CAF\tK6", "TC\tLOGIT", "TC\tTASKOVER"]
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


def test_twiddle_vardelay_and_longcall():
    body = entry("@MAINJOB\tCAF\tK10", "TC\tTWIDDLE", "ADRES\tTASKV", "RELINT",
                 "EXTEND", "DCA\tLTIME", "TC\tLONGCALL", "2CADR\tTASKD", "RELINT",
                 "TC\tENDOFJOB",
                 "@TASKV\t\tCAF\tK1", "TC\tLOGIT", "CAF\tK20", "TC\tVARDELAY",
                 "CAF\tK2", "TC\tLOGIT", "TC\tTASKOVER",
                 "@LTIME\t\tDEC\t1", "DEC\t616") + TASKS   # 16384 + 616 = 17000 cs = 170 s
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.2)
    assert log(lgc) == [1]            # TASKV at 0.1 s, then waiting 0.2 s
    lgc.run(seconds=0.2)
    assert log(lgc) == [1, 2]
    lgc.run(seconds=169.0)            # LONGCALL beyond 162.5 s: in two waitlist steps
    assert log(lgc) == [1, 2]
    lgc.run(seconds=1.0)
    assert log(lgc) == [1, 2, 4]
