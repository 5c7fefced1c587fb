"""The native Executive on the project rope (REF §8; Luminary099 EXECUTIVE.agc): priorities,
yielding, sleeping and waking, VAC and core-set exhaustion (1201/1202 and the software restart),
the idle job and COMP ACTY.  Everything is checked through erasable cells, channels and the
DSKY relay rows, as the real machine would show it."""

from agc.devices.dsky import decode_relay_rows
from agc.sched import cells as C
from agc.sched.introspect import jobs, vac_use

from .rope import build, log, restart_table

CONSTS = """
K1\t\tDEC\t1
K2\t\tDEC\t2
K3\t\tDEC\t3
K4\t\tDEC\t4
K5\t\tDEC\t5
K6\t\tDEC\t6
K10\t\tDEC\t10
PRIO10\t\tOCT\t10000
PRIO20\t\tOCT\t20000
PRIO30\t\tOCT\t30000
"""
WAKE = "@WAKEADR\tGENADR\tSLEEPER +4"  # the word after SLEEPER's TC JOBSLEEP


def prog(body: str, *entries: str) -> str:
    return restart_table(*(entries or ("1, 20000, MAINJOB",))) + "\t\tSETLOC\t5100\n" + body + CONSTS


def entry(*lines):
    return "".join(f"\t\t{ln}\n" if not ln.startswith("@") else ln[1:] + "\n" for ln in lines)


LOW_HIGH = entry("@JOBLOW\t\tCAF\tK3", "TC\tLOGIT", "TC\tENDOFJOB",
                 "@JOBHIGH\tCAF\tK4", "TC\tLOGIT", "TC\tENDOFJOB")


def test_higher_priority_job_runs_when_the_running_one_ends():
    # REF §8: NOVAC only sets NEWJOB; the running job goes on until it ends or yields, and
    # ENDOFJOB starts the highest waiting job first.
    body = entry("@MAINJOB\tCAF\tK1", "TC\tLOGIT", "CAF\tPRIO10", "TC\tNOVAC", "2CADR\tJOBLOW",
                 "CAF\tPRIO30", "TC\tNOVAC", "2CADR\tJOBHIGH", "RELINT", "CAF\tK2", "TC\tLOGIT",
                 "TC\tENDOFJOB") + LOW_HIGH
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.3)
    assert log(lgc) == [1, 2, 4, 3]
    # all done: every core set and VAC area free, the idle job running with COMP ACTY off
    assert jobs(lgc.machine.mem) == []
    assert not any(vac_use(lgc.machine.mem))
    assert lgc.read("NEWJOB") == C.NEG0
    assert not lgc.read_channel(0o11) & 0o2


def test_basic_job_yields_with_chang1():
    # CCS NEWJOB; TC CHANG1: the waiting higher job runs at once, then the yielder resumes.
    body = entry("@MAINJOB\tCAF\tPRIO30", "TC\tNOVAC", "2CADR\tJOBHIGH", "RELINT",
                 "CCS\tNEWJOB", "TC\tCHANG1", "CAF\tK2", "TC\tLOGIT", "TC\tENDOFJOB") + LOW_HIGH
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.3)
    assert log(lgc) == [4, 2]


def test_job_sleeps_until_woken():
    # JOBSLEEP complements PRIORITY and frees the CPU; JOBWAKE on the same address makes it
    # runnable again, and it resumes at that address.
    body = entry("@MAINJOB\tCAF\tPRIO10", "TC\tNOVAC", "2CADR\tWAKER", "RELINT",
                 "TC\tSLEEPER",
                 "@SLEEPER\tCAF\tK1", "TC\tLOGIT", "CAF\tWAKEADR", "TC\tJOBSLEEP",
                 "CAF\tK2", "TC\tLOGIT", "TC\tENDOFJOB",
                 "@WAKER\t\tCAF\tK3", "TC\tLOGIT", "CAF\tWAKEADR", "TC\tJOBWAKE", "RELINT",
                 "CAF\tK4", "TC\tLOGIT", "TC\tENDOFJOB", WAKE)
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.3)
    # sleeper logs 1 and sleeps; the low job runs (3), wakes it (prio 20 > 10: NEWJOB set) and
    # ends (4); the woken job resumes after its JOBSLEEP (2)
    assert log(lgc) == [1, 3, 4, 2]


def test_sleeping_job_is_visible_as_asleep():
    body = entry("@MAINJOB\tTC\tSLEEPER",
                 "@SLEEPER\tCAF\tK1", "TC\tLOGIT", "CAF\tWAKEADR", "TC\tJOBSLEEP",
                 "CAF\tK2", "TC\tLOGIT", "TC\tENDOFJOB", WAKE)
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.2)
    assert log(lgc) == [1]
    (j,) = jobs(lgc.machine.mem)
    assert j.state == "asleep" and j.priority == 0o20
    # the sleeper's PRIORITY word is the complement of prio 20 + NOVAC's "VAC" (MPAC - 36D)
    assert lgc.read("PRIORITY") == ~(0o20000 + C.MPAC - 36) & 0o77777
    assert lgc.read("NEWJOB") == C.NEG0  # idling


def test_findvac_takes_a_vac_area_and_endofjob_frees_it():
    body = entry("@MAINJOB\tCAF\tPRIO30", "TC\tFINDVAC", "2CADR\tVJOB", "RELINT",
                 "CCS\tNEWJOB", "TC\tCHANG1", "TC\tENDOFJOB",
                 "@VJOB\t\tCA\tFIXLOC", "TC\tLOGIT", "CA\tVAC1USE", "TC\tLOGIT", "TC\tENDOFJOB")
    lgc = build(prog(body), groups={1: 1})
    lgc.run(seconds=0.3)
    # the job saw FIXLOC = VAC1 (0401) and VAC1USE taken (0); afterwards VAC1USE is 0400 again
    assert log(lgc) == [0o401, 0]
    assert lgc.read("VAC1USE") == 0o400


def _exhaust(call: str, n: int) -> str:
    lines = ["@MAINJOB\tTC\tNEWPHASE", "OCT\t1000"]  # group 1 to phase 0: no restart loop
    for _ in range(n):
        lines += ["CAF\tPRIO10", f"TC\t{call}", "2CADR\tJOBLOW"]
    lines += ["RELINT", "CAF\tK6", "TC\tLOGIT", "TC\tENDOFJOB"]
    return entry(*lines) + LOW_HIGH


def _lamps(lgc):
    return decode_relay_rows(lgc.machine.relay_rows(), lgc.read_channel(0o11), lgc.mct).lamps


def test_sixth_findvac_is_alarm_1201_and_a_software_restart():
    # REF §8: no VAC area -> BAILOUT 1201: the alarm, every job dropped, the active groups
    # restarted (none here, so P00).
    lgc = build(prog(_exhaust("FINDVAC", 6)), groups={1: 1})
    lgc.run(seconds=1.0)
    assert lgc.read("FAILREG") == 0o1201
    assert log(lgc) == []  # the five jobs entered were dropped before they ran; main never logged
    assert any(w == "software restart" and c == 0o1201 for _, w, c in lgc.os.restarts.log)
    assert lgc.read("MODREG") == 0  # P00
    assert "PROG" in _lamps(lgc)


def test_eighth_job_is_alarm_1202():
    # 8 core sets: the running job and 7 more; the 8th NOVAC finds none -> BAILOUT 1202.
    lgc = build(prog(_exhaust("NOVAC", 7)), groups={1: 1})
    lgc.run(seconds=0.5)
    assert lgc.read("FAILREG") == 0  # 7 fit
    assert log(lgc) == [6] + [3] * 7
    lgc = build(prog(_exhaust("NOVAC", 8)), groups={1: 1})
    lgc.run(seconds=1.0)
    assert lgc.read("FAILREG") == 0o1202
    assert "PROG" in _lamps(lgc)


def test_comp_acty_is_on_while_a_job_runs():
    # a job that loops for a while with COMP ACTY watched on channel 11 (REF §8: NUDIRECT
    # turns it on, the idle job off)
    body = entry("@MAINJOB\tCAF\tK1", "TC\tLOGIT",
                 "@SPIN\t\tCCS\tCNT", "TCF\tSPIN2", "TCF\tDONE", "TCF\tDONE", "TCF\tDONE",
                 "@SPIN2\t\tTS\tCNT", "CCS\tNEWJOB", "TC\tCHANG1", "TCF\tSPIN",
                 "@DONE\t\tTC\tENDOFJOB")
    lgc = build(prog(body), groups={1: 1})
    lgc.machine.mem[lgc.erasable["CNT"]] = 12000
    lgc.run(seconds=0.05)
    assert lgc.read_channel(0o11) & 0o2
    lgc.run(seconds=2.0)
    assert lgc.read("CNT") == 0
    assert not lgc.read_channel(0o11) & 0o2


def test_interpretive_job_yields_at_danzig_and_resumes_intact():
    # REF §7/§8: the interpreter polls NEWJOB between words; a higher job entered by a task
    # runs at once (CHANG2 swaps the core sets), and the interpretive job resumes with its
    # MPAC, MODE, LOC and VAC area as they were.
    body = entry("@MAINJOB\tCAF\tK10", "TC\tWAITLIST", "2CADR\tTASKH", "RELINT",
                 "TC\tINTPRET", "AXT,1\tSSP", "300D", "S1", "1", "DLOAD", "QUART",
                 "STORE\t10D",                                  # 1/4 kept in the VAC area
                 "@ILOOP\t\tDAD", "TINY", "TIX,1", "ILOOP",     # 300 x 2^-20 added
                 "DSU", "10D", "STORE\tPROD", "EXIT",
                 "CAF\tK2", "TC\tLOGIT", "TC\tNEWPHASE", "OCT\t1000", "TC\tENDOFJOB",
                 "@TASKH\t\tCAF\tPRIO30", "TC\tNOVAC", "2CADR\tJOBHIGH", "TC\tTASKOVER",
                 "@QUART\t\t2DEC\t.25", "@TINY\t\t2DEC\t1 B-20") + LOW_HIGH
    lgc = build(prog(body, "2, 10000, MAINJOB") + "\t\tSETLOC\t1150\nPROD\t\tERASE\t+1\n",
                groups={1: 1})
    lgc.run(seconds=0.2)
    assert log(lgc) == [4]          # the high job ran in the middle of the loop
    assert [j.interpretive for j in jobs(lgc.machine.mem)] == [False]  # the loop job runs again
    lgc.run(seconds=1.0)
    assert log(lgc) == [4, 2]
    # 1/4 + 300 x 2^-20 - 1/4 = 300 x 2^-20: the accumulator survived the job switch
    got = (lgc.read("PROD") * 16384 + lgc.read("PROD", 1)) * 2.0 ** -28
    assert got == 300 * 2.0 ** -20


def test_priochng_lets_a_higher_waiting_job_run_first():
    body = entry("@MAINJOB\tCAF\tPRIO20", "TC\tNOVAC", "2CADR\tJOBHIGH", "RELINT",
                 "CAF\tK1", "TC\tLOGIT",
                 "CAF\tPRIO10", "TC\tPRIOCHNG",   # now below the waiting job: it runs first
                 "CAF\tK2", "TC\tLOGIT", "TC\tENDOFJOB") + LOW_HIGH
    lgc = build(prog(body, "1, 30000, MAINJOB"), groups={1: 1})
    lgc.run(seconds=0.3)
    assert log(lgc) == [1, 4, 2]


def test_rr_cdu_pulse_flood_raises_the_duty_cycle_by_one_mct_a_pulse():
    # issue 6 / Apollo 11: a rendezvous-radar CDU flooding CDUT with counter pulses steals one
    # MCT a pulse; the duty cycle (the share of MCTs outside the idle job) rises by the share
    # of the MCTs the pulses took, whether they land in a job, an interrupt or the idle loop.
    from agc import layout as Lay
    from agc.system import LGC

    def run(flood):
        lgc = LGC.system()
        lgc.load_pad("erasable_loads/system_demo.toml")   # the 2 s cycle: about half busy
        lgc.run(seconds=2.005)
        m0, i0 = lgc.mct, lgc.os.executive.idle_total()
        c0 = int(lgc.machine.st[Lay.S_CTR_CYCLES])
        if flood:   # 6 kHz-ish: a pulse every 14 MCT (13 between, 1 its own)
            lgc.queue_counter(Lay.CDUT, "PCDU", count=10 ** 7, at=lgc.mct, interval=13)
        lgc.run(seconds=10.0)
        span = lgc.mct - m0
        duty = 1 - (lgc.os.executive.idle_total() - i0) / span
        return duty, (int(lgc.machine.st[Lay.S_CTR_CYCLES]) - c0) / span, lgc.read("CYCLES")

    d0, c0, n0 = run(False)
    d1, c1, n1 = run(True)
    pulses_share = c1 - c0                     # the MCTs the flood's pulses took
    assert 1 / 16 < pulses_share <= 1 / 14
    assert abs((d1 - d0) - pulses_share) < 0.002
    assert n1 == n0                            # the cycle still keeps up
