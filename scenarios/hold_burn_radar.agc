# Filename:	hold_burn_radar.agc
# Purpose:	The program of scenarios/hold_burn_radar.toml: the project rope's operating
#		layer plus one waitlist task, every 100 ms, that
#		  1. holds an attitude through CDU drive: for each gimbal it sends the error
#		     THETAD - CDU (in error-counter pulses of 4 CDU counts, as Luminary's coarse
#		     align scales them) to CDUXCMD/CDUYCMD/CDUZCMD, less what it sent before,
#		     with the ISS error counters enabled (channel 12 bit 6) and the drive bits
#		     (channel 14 bits 13-15) set; the control model turns the errors into rates;
#		  2. after IGNPASS passes lights the descent engine (channel 11 bit 13), first
#		     sending THRPULS throttle pulses (THRUST, channel 14 bit 4), and shuts it
#		     down (bit 14) once PIPAX has counted DVPULSES pulses (1 cm/s each);
#		  3. reads a radar each pass, cycling through RR range, RR range rate, LR
#		     velocity X, Y, Z and LR altitude (radar.agc stores the words), with the
#		     RR on auto track (channel 12 bit 14) and the LR antenna commanded to
#		     position 2 (bit 13).
#		Restart group 1 starts the task (the scenario's pad load sets its phase).

$../programs/system/system.agc

CHAN12		EQUALS	12
CHAN14		EQUALS	14
CDUX		EQUALS	32
PIPAX		EQUALS	37
CDUXCMD		EQUALS	50
THRUST		EQUALS	55

		SETLOC	1343
THETAD		ERASE	+2		# the attitude to hold: CDUX, CDUY, CDUZ counts (octal)
ERRSENT		ERASE	+2		# error pulses sent so far, a gimbal
IGNPASS		ERASE			# @SP 1 B-14  passes (100 ms) before ignition
DVPULSES	ERASE			# @SP 1 B-14  PIPAX pulses at which the engine goes off
THRPULS		ERASE			# @SP 1 B-14  throttle pulses sent at ignition
PASSES		ERASE			# @SP 1 B-14  passes done
BURNST		ERASE			# @SP 1 B-14  0 before the burn, 1 burning, 2 done
RADPHASE	ERASE			# @SP 1 B-14  the next radar read (0-5)
AXIS		ERASE
WANT		ERASE

		BANK	24
		EBANK=	THETAD
HOLDTASK	CAF	TENCS		# again in 100 ms
		TC	WAITLIST
		EBANK=	THETAD
		2CADR	HOLDTASK
		INCR	PASSES

		CAF	HBIT6		# the ISS error counters on
		EXTEND
		WOR	CHAN12
		CAF	HBIT14		# RR auto track on
		EXTEND
		WOR	CHAN12
		CAF	HBIT13		# LR to position 2 (hover: the antenna along the body)
		EXTEND
		WOR	CHAN12

# 1. the attitude hold
		CAF	HTWO
HOLDAX		TS	AXIS
		INDEX	AXIS
		CA	THETAD
		EXTEND
		INDEX	AXIS
		MSU	CDUX		# THETAD - CDU, the short way round
		EXTEND
		MP	HBIT13		# / 4: error-counter pulses
		TS	WANT
		INDEX	AXIS
		CS	ERRSENT
		AD	WANT		# what the counter lacks
		INDEX	AXIS
		TS	CDUXCMD
		CA	WANT
		INDEX	AXIS
		TS	ERRSENT
		CCS	AXIS
		TCF	HOLDAX
		CAF	DRIVEXYZ
		EXTEND
		WOR	CHAN14

# 2. the burn
		CCS	BURNST
		TCF	BURNING		# 1 (or 2, below)
		TCF	PREBURN		# 0
PREBURN		CS	PASSES
		AD	IGNPASS
		EXTEND
		BZMF	IGNITE
		TCF	RADREAD
IGNITE		CA	THRPULS
		TS	THRUST
		CAF	HBIT4
		EXTEND
		WOR	CHAN14
		CAF	HBIT13		# ENGINE ON
		EXTEND
		WOR	DSALMOUT
		CAF	HONE
		TS	BURNST
		TCF	RADREAD
BURNING		CCS	A		# BURNST - 1: 0 burning, 1 done
		TCF	RADREAD
		CS	PIPAX		# burning: PIPAX >= DVPULSES?
		AD	DVPULSES
		EXTEND
		BZMF	CUTOFF
		TCF	RADREAD
CUTOFF		CS	HBIT13
		EXTEND
		WAND	DSALMOUT
		CAF	HBIT14		# ENGINE OFF
		EXTEND
		WOR	DSALMOUT
		CAF	HTWO
		TS	BURNST

# 3. a radar read
RADREAD		CS	RADBITS		# drop the last select and activity
		EXTEND
		WAND	CHAN13
		INDEX	RADPHASE
		CA	RADCODES
		EXTEND
		WOR	CHAN13
		CS	RADPHASE	# next phase, 5 -> 0
		AD	HFIVE
		EXTEND
		BZF	RADWRAP
		INCR	RADPHASE
		TC	TASKOVER
RADWRAP		CA	ZERO
		TS	RADPHASE
		TC	TASKOVER

TENCS		DEC	10
HONE		OCT	1
HTWO		OCT	2
HFIVE		OCT	5
HBIT4		OCT	10
HBIT6		OCT	40
HBIT13		OCT	10000
HBIT14		OCT	20000
DRIVEXYZ	OCT	70000		# channel 14 bits 13-15: drive CDU Z, Y, X
RADBITS		OCT	17
RADCODES	OCT	11		# RR range
		OCT	12		# RR range rate
		OCT	14		# LR velocity X
		OCT	15		# LR velocity Y
		OCT	16		# LR velocity Z
		OCT	17		# LR altitude

# --- restart table: group 1 runs the task ------------------------------------------------------
		SETLOC	4400
RESTARTTAB	ADRES	GROUP1
		OCT	0
		OCT	0
		OCT	0
		OCT	0
		OCT	0
GROUP1		DEC	1		# phases
		DEC	3		# phase 1: a waitlist task
		DEC	1		#   1 cs after the restart
		EBANK=	THETAD
		2CADR	HOLDTASK
