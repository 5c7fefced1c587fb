"""PINBALL on the project rope, through the DSKY device only (keys on channel 15 + KEYRUPT1,
the display from the relay words T4RUPT sends on channel 10 and the channel-11 lamps): the
issue's transcripts.  REF §9: VERB/NOUN two digits; +/- decimal (5 digits) or octal; OPR ERR on
illegal input; RSET clears it, the PROG lamp and FAILREG; V35 lamp test; V16N36 the clock;
V37 change program; V05N09 alarm codes; machine-address nouns ask for the address in R3."""

from agc.devices.dsky import Dsky
from agc.system import LGC


def booted():
    lgc = LGC.system()                   # cold start: 1107, fresh start, P00
    dsky = Dsky(lgc)
    lgc.run(seconds=2.0)
    return lgc, dsky


def on(d, lamp):
    """A lamp is on: lit, or in its flashing cycle (OPR ERR, KEY REL and V/N flash)."""
    return lamp in d.lamps or lamp in d.flashing


def keys(lgc, dsky, text, settle=1.5):
    dsky.key_sequence(text)
    lgc.run(seconds=settle)              # T4RUPT sends one row every 120 ms
    return dsky.poll()


def test_v35_lamp_test_then_back():
    lgc, dsky = booted()
    d = keys(lgc, dsky, "V35E")
    assert (d.prog, d.verb, d.noun) == ("88", "88", "88")
    assert d.r1 == d.r2 == d.r3 == "+88888"
    assert {"TEMP", "UPLINK ACTY", "PROG"} <= d.lamps
    assert all(on(d, x) for x in ("OPR ERR", "KEY REL", "VERB/NOUN FLASH"))
    lgc.run(seconds=5.0)
    d = dsky.poll()
    assert d.prog == "00" and not on(d, "OPR ERR") and not on(d, "VERB/NOUN FLASH")


def test_v16n36_shows_the_clock_counting():
    lgc, dsky = booted()
    d1 = keys(lgc, dsky, "V16N36E")
    assert (d1.verb, d1.noun) == ("16", "36")
    assert d1.r1 == "+00000" and d1.r2 == "+00000"        # hours, minutes
    s1 = int(d1.r3[1:])                                    # seconds x 100
    lgc.run(seconds=3.0)
    s2 = int(dsky.poll().r3[1:])
    assert 250 <= s2 - s1 <= 350                           # it counts (updated every second)
    t = lgc.read("TIME1")
    assert abs(s2 - t) <= 150                              # and it is TIME1 (cs) it shows


def test_v37_00_goes_to_p00_and_a_missing_program_is_opr_err():
    lgc, dsky = booted()
    d = keys(lgc, dsky, "V37E00E")
    assert d.prog == "00" and not on(d, "OPR ERR") and lgc.read("MODREG") == 0
    d = keys(lgc, dsky, "V37E63E")                         # no P63 in this rope yet
    assert on(d, "OPR ERR")


def test_v21n01_octal_and_decimal_loads_then_v01_and_v05_display():
    lgc, dsky = booted()
    d = keys(lgc, dsky, "V21N01E")
    assert on(d, "VERB/NOUN FLASH")                    # the address is requested
    d = keys(lgc, dsky, "1100E")
    assert on(d, "VERB/NOUN FLASH")                    # now R1's data
    d = keys(lgc, dsky, "12345E")
    assert not on(d, "VERB/NOUN FLASH")
    assert lgc.machine.mem[0o1100] == 0o12345              # octal: the word itself
    keys(lgc, dsky, "V21N01E1101E+25000E")                 # decimal fraction .25000
    assert lgc.machine.mem[0o1101] == 0o10000
    keys(lgc, dsky, "V21N01E1102E-50000E")                 # -.5
    assert lgc.machine.mem[0o1102] == 0o57777
    d = keys(lgc, dsky, "V01N01E1100E")
    assert (d.verb, d.noun, d.r1, d.r3) == ("01", "01", " 12345", " 01100")
    d = keys(lgc, dsky, "V05N01E1100E")
    assert (d.r1, d.r2, d.r3) == (" 12345", " 10000", " 57777")
    d = keys(lgc, dsky, "V06N01E1100E")
    assert (d.r2, d.r3) == ("+25000", "-50000")


def test_illegal_input_is_opr_err_and_rset_clears_it():
    lgc, dsky = booted()
    assert on(keys(lgc, dsky, "V99E"), "OPR ERR")      # no such verb
    assert not on(keys(lgc, dsky, "R"), "OPR ERR")
    assert on(keys(lgc, dsky, "V01N77E"), "OPR ERR")   # no such noun
    keys(lgc, dsky, "R")
    assert on(keys(lgc, dsky, "5"), "OPR ERR")         # a digit with nothing asked
    keys(lgc, dsky, "R")
    d = keys(lgc, dsky, "V21N01E1100E+1234E")              # decimal needs 5 digits
    assert on(d, "OPR ERR") and on(d, "VERB/NOUN FLASH")   # still asking
    d = keys(lgc, dsky, "R5E")                             # the fifth digit completes it
    assert not on(d, "VERB/NOUN FLASH")
    assert lgc.machine.mem[0o1100] == round(0.12345 * 16384)
    keys(lgc, dsky, "R")
    assert on(keys(lgc, dsky, "V21N01E1100E8"), "OPR ERR")     # 8 is not octal
    keys(lgc, dsky, "R")
    assert on(keys(lgc, dsky, "V21N01E+"), "OPR ERR")           # the address is octal
    keys(lgc, dsky, "R")
    assert on(keys(lgc, dsky, "V06N09E"), "OPR ERR")            # octal-only noun, decimal verb
    keys(lgc, dsky, "R")
    assert on(keys(lgc, dsky, "V01N36E"), "OPR ERR")            # decimal-only noun, octal verb
    keys(lgc, dsky, "R")
    assert on(keys(lgc, dsky, "V21N09E+12345E"), "OPR ERR")     # decimal into an octal noun


def test_v05n09_after_a_forced_alarm_and_rset():
    lgc, dsky = booted()
    d = keys(lgc, dsky, "V05N09E")
    assert d.r1 == " 01107" and "PROG" in d.lamps          # the cold start's alarm
    d = keys(lgc, dsky, "R")
    assert "PROG" not in d.lamps and lgc.read("FAILREG") == 0
    lgc.os.restarts.alarm(0o1520)                          # a program alarm (V37 not permitted)
    d = keys(lgc, dsky, "V05N09E")
    assert (d.r1, d.r2, d.r3) == (" 01520", " 00000", " 00000") and "PROG" in d.lamps


# --- program displays: NVSUB, ENDIDLE, NVSUBUSY (REF §9) ------------------------------------
from sched.rope import build, log, restart_table  # noqa: E402  (tests/ is on sys.path)

PROGRAM = """
\t\tSETLOC\t1160
FLASH\t\tERASE\t\t\t# nonzero: the program calls FLASHON
\t\tSETLOC\t5100
PJOB\t\tCAF\tVNCODE
\t\tTC\tNVSUB
\t\tTC\tBUSY
\t\tCA\tFLASH
\t\tEXTEND
\t\tBZF\tNOFLASH
\t\tTC\tFLASHON
NOFLASH\t\tTC\tENDIDLE
\t\tTC\tTERM
\t\tTC\tPROCEED
\t\tTC\tDATAIN
BUSY\t\tCAF\tWAKEB
\t\tTC\tNVSUBUSY
\t\tCAF\tK4
\t\tTC\tLOGIT
\t\tTCF\tPJOB
TERM\t\tCAF\tK1
\t\tTCF\tDONE
PROCEED\t\tCAF\tK2
\t\tTCF\tDONE
DATAIN\t\tCAF\tK3
DONE\t\tTC\tLOGIT
\t\tTC\tNEWPHASE
\t\tOCT\t1000
\t\tTC\tENDOFJOB
WAKEB\t\tGENADR\tBUSY +2
K1\t\tDEC\t1
K2\t\tDEC\t2
K3\t\tDEC\t3
K4\t\tDEC\t4
"""


def program(vn: int):
    """A job that shows verb/noun ``vn`` (0VVVVVVVNNNNNNN) through NVSUB and waits in ENDIDLE;
    it logs 1 (terminate), 2 (proceed), 3 (data in), or 4 after waiting for KEY REL."""
    lgc = build(restart_table("1, 20000, PJOB") + PROGRAM + f"VNCODE\t\tOCT\t{vn:o}\n",
                groups={1: 1})
    dsky = Dsky(lgc)
    return lgc, dsky


def test_nvsub_display_and_endidle_answers():
    for answer, want in (("V33E", [2]), ("V34E", [1]), ("V32E", [3]), ("PRO", [2])):
        lgc, dsky = program((6 << 7) | 36)             # V06N36: the clock, for the crew
        lgc.run(seconds=1.5)
        d = dsky.poll()
        assert (d.verb, d.noun) == ("06", "36") and d.r1 == "+00000"
        assert log(lgc) == []                          # asleep in ENDIDLE
        if answer == "PRO":
            dsky.press("PRO")
            lgc.run(seconds=0.5)
            dsky.release_pro()
        else:
            dsky.key_sequence(answer)
        lgc.run(seconds=0.5)
        assert log(lgc) == want, answer


def test_nvsub_load_request_wakes_the_program_when_the_data_are_in():
    lgc, dsky = program((21 << 7) | 6)                 # V21N06: load option code 1
    lgc.run(seconds=1.5)
    d = dsky.poll()
    assert (d.verb, d.noun) == ("21", "06") and on(d, "VERB/NOUN FLASH")
    dsky.key_sequence("12345E")
    lgc.run(seconds=0.5)
    assert log(lgc) == [3]
    assert lgc.machine.mem[0o1144] == 0o12345          # OPTION1
    assert not on(dsky.poll(), "VERB/NOUN FLASH")


def test_nvsub_while_the_crew_keys_waits_for_key_rel():
    lgc, dsky = program((6 << 7) | 36)
    dsky.press("VERB")                                 # the crew has the DSKY before the job
    lgc.run(seconds=1.5)
    d = dsky.poll()
    assert log(lgc) == [] and on(d, "KEY REL") and d.noun == "  "   # NVSUBUSY: asleep
    dsky.key_sequence("K")                             # KEY REL: the job tries again
    lgc.run(seconds=1.5)
    d = dsky.poll()
    assert log(lgc) == [4] and (d.verb, d.noun) == ("06", "36") and not on(d, "KEY REL")


def test_v27_v07_and_nouns_06_08_10():
    lgc, dsky = booted()
    d = keys(lgc, dsky, "V27N02E4100E")               # fixed memory at FCADR 04100
    assert d.r1 == " %05o" % int(lgc.machine.rom[2 * 0o2000 + 0o100]) and d.r3 == " 04100"
    lgc.machine.mem[0o1100], lgc.machine.mem[0o1101] = 0o20000, 0o1   # 1/2 + 2^-28
    d = keys(lgc, dsky, "V07N01E1100E")
    assert (d.r1, d.r2) == ("+50000", "+00037")       # .50000000373 to 10 digits
    lgc.machine.mem[0o1144:0o1147] = [0o1, 0o2, 0o3]
    d = keys(lgc, dsky, "V05N06E")
    assert (d.r1, d.r2, d.r3) == (" 00001", " 00002", " 00003")
    d = keys(lgc, dsky, "V01N10E11E")                  # channel 11 (the lamps)
    shown = int(d.r1, 8)
    assert shown & 0o2                                 # COMP ACTY: the CHARIN job was running
    assert shown & ~0o2 == int(lgc.read_channel(0o11)) & ~0o2
    d = keys(lgc, dsky, "V05N08E")
    assert (d.verb, d.noun) == ("05", "08") and not on(d, "OPR ERR")


def test_please_perform_request_flashes_and_waits_for_pro():
    # V50N25 (please perform, checklist code in R1) shown by a program with FLASHON, then
    # ENDIDLE: the crew reads the checklist code and keys PRO
    lgc, dsky = program((50 << 7) | 25)
    lgc.machine.mem[0o1160] = 1          # FLASH: the program calls FLASHON
    lgc.machine.mem[0o1045] = 0o203      # DSPTEM1: the checklist code
    lgc.run(seconds=1.5)
    d = dsky.poll()
    assert (d.verb, d.noun, d.r1) == ("50", "25", " 00203") and on(d, "VERB/NOUN FLASH")
    dsky.press("PRO")
    lgc.run(seconds=0.5)
    dsky.release_pro()
    lgc.run(seconds=0.5)
    assert log(lgc) == [2] and not on(dsky.poll(), "VERB/NOUN FLASH")


def test_v36_fresh_start_clears_the_alarms_and_goes_to_p00():
    lgc, dsky = booted()                               # the cold start left 1107 and PROG lit
    lgc.machine.mem[lgc.erasable["MODREG"]] = 0o77777
    d = keys(lgc, dsky, "V36E", settle=2.5)
    assert lgc.read("FAILREG") == 0 and "PROG" not in d.lamps
    assert lgc.read("MODREG") == 0 and d.prog == "00"  # P00 ran after the fresh start
    assert [r for r in lgc.os.restarts.log if r[1] == "fresh start"][-1][0] > 2 * 85333
