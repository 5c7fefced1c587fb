# Filename:	cycle.agc
# Purpose:	The demonstration main job of the project rope until a landing exists: a
#		2-second guidance-like cycle.  A waitlist task (the minor cycle) re-arms itself
#		every 2 s and enters an interpretive job (the major cycle) that runs a few
#		hundred interpretive ops of the kinds guidance uses (cross and dot products,
#		UNIT, MXV, SQRT, SIN, DMP, DDV) and counts its passes.  Restart group 1 protects
#		the cycle: after a restart the task is scheduled again.
#		It exercises the operating layer the way a flight program does, and is what
#		bench/bench_interp.py times as "the 2-second guidance cycle".

# --- erasable (E4) ----------------------------------------------------------------------------
		SETLOC	2000		# E4,1400
RN		ERASE	+5		# @VEC 1 B-1  a position-like vector
VN		ERASE	+5		# @VEC 1 B-1  a velocity-like vector
RTEMP		ERASE	+5		# @VEC 1 B-2  MXV(VN) / 2 + RN
TEMP1		ERASE	+1		# @DP 1 B-1   SQRT(...) + KBIAS
TEMP2		ERASE	+1		# @DP 1 B-1   SIN(TEMP1) / KGAIN2
CYCLES		ERASE			# @SP 1 B-14  major cycles completed
		SETLOC	1160
CYCLOOPS	ERASE			# @SP 1 B-14  the loop count of one major cycle

		BANK	22
		EBANK=	RN
# --- the minor cycle: a task every 2 s --------------------------------------------------------
CYCTASK		CAF	TWOSEC
		TC	WAITLIST
		EBANK=	RN
		2CADR	CYCTASK
		CAF	PRIO20C
		TC	FINDVAC
		EBANK=	RN
		2CADR	CYCJOB
		TC	TASKOVER

# --- the major cycle: an interpretive job ---------------------------------------------------
CYCJOB		CA	CYCLOOPS
		EXTEND
		BZF	CYCDONE		# 0 loops: nothing to do
		TS	CYCN
		TC	INTPRET
		LXA,1
			CYCN		# X1 := the loop count
		SSP
			S1
			1		# TIX steps X1 by 1
CYCLOOP		SETPD	VLOAD		# the push-down list from its start each pass
			0
			RN
		VXV	UNIT		# a half-unit normal to RN and VN
			VN
		PUSH	DOT		# (pushed) . VN
			VN
		DMP	ABS
			KGAIN
		SQRT	DAD
			KBIAS
		STORE	TEMP1
		VLOAD	MXV
			VN
			ROTM
		VSR1	VAD
			RN
		STORE	RTEMP
		DLOAD	SIN
			TEMP1
		DDV
			KGAIN2
		STORE	TEMP2
		TIX,1
			CYCLOOP
		EXIT
		INCR	CYCLES
CYCDONE		TC	ENDOFJOB

TWOSEC		DEC	200		# 2 s in centiseconds
PRIO20C		OCT	20000
KGAIN		2DEC	.375
KBIAS		2DEC	.0625
KGAIN2		2DEC	.75
ROTM		2DEC	.8		# a scaled rotation about z: [.8 -.6 0; .6 .8 0; 0 0 1]/1
		2DEC	-.6
		2DEC	0
		2DEC	.6
		2DEC	.8
		2DEC	0
		2DEC	0
		2DEC	0
		2DEC	.99999999

		SETLOC	1161
CYCN		ERASE			# the loop counter's start value

# --- restart table (docs/operating_layer.md) ---------------------------------------------------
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
		EBANK=	RN
		2CADR	CYCTASK
