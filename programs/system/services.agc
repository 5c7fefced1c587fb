# Filename:	services.agc
# Purpose:	The entry points of the operating layer.  agc runs these natively (agc/interp,
#		agc/sched): the CPU stops before the word at each label and Python does what the
#		Luminary099 routine of the same name does, on the same erasable cells, charging
#		its MCTs (docs/operating_layer.md).  The words here are only what a machine
#		without the native services would find: a jump to NATIVE, which stops it.
#		All in fixed-fixed memory (bank 02), so any bank can call them with a TC.

		SETLOC	4100

# --- the interpreter (INTERPRETER.agc) -------------------------------------------------------
INTPRET		TCF	NATIVE		# TC INTPRET: interpretive code follows
		NOOP
		NOOP
		TCF	NATIVE		# INTPRET +3: branches and resumed jobs re-enter here
DANZIG		TCF	NATIVE		# the dispatcher; RTB routines return with TCF DANZIG
NOIBNKSW	TCF	NATIVE		# the dispatcher after SETPD

# --- the Executive (EXECUTIVE.agc) -----------------------------------------------------------
NOVAC		TCF	NATIVE		# CAF PRIOnn; TC NOVAC; 2CADR job
FINDVAC		TCF	NATIVE		# CAF PRIOnn; TC FINDVAC; 2CADR job (interpretive jobs)
SPVAC		TCF	NATIVE
CHANG1		TCF	NATIVE		# CCS NEWJOB; TC CHANG1 (a basic job yields)
JOBSLEEP	TCF	NATIVE		# CA wakeadr; TC JOBSLEEP
JOBWAKE		TCF	NATIVE		# CA wakeadr; TC JOBWAKE
PRIOCHNG	TCF	NATIVE		# CAF PRIOnn; TC PRIOCHNG
ENDOFJOB	TCF	NATIVE
DUMMYJOB	TCF	NATIVE
NUDIRECT	TCF	NATIVE
NUCHANG2	TCF	NATIVE

# The idle loop: COMP ACTY is off while the machine runs here.
ADVAN		CCS	NEWJOB
		TCF	NUCHANG2	# a job waits: change to it
		TCF	NUDIRECT	# the job is in core set 0 already
		TCF	ADVAN
		TCF	ADVAN		# -0: nothing to do (a flight rope runs SELFCHK here)

# --- the Waitlist (WAITLIST.agc) ---------------------------------------------------------------
WAITLIST	TCF	NATIVE		# CA dt; TC WAITLIST; 2CADR task
TWIDDLE		TCF	NATIVE		# CA dt; TC TWIDDLE; ADRES task
FIXDELAY	TCF	NATIVE		# TC FIXDELAY; DEC dt (in a task)
VARDELAY	TCF	NATIVE		# CA dt; TC VARDELAY (in a task)
LONGCALL	TCF	NATIVE		# EXTEND; DCA dt; TC LONGCALL; 2CADR task
LONGCYCL	TCF	NATIVE
T3RUPT		TCF	NATIVE
TASKOVER	TCF	NATIVE		# the end of every task
SVCT3		TC	TASKOVER	# ENDTASK: the task of an empty waitlist slot
RESUMEX		RESUME			# where the services return from an interrupt

# --- alarms, aborts, restarts (ALARM_AND_ABORT.agc, FRESH_START_AND_RESTART.agc) -------------
ALARM		TCF	NATIVE		# TC ALARM; OCT code
BAILOUT		TCF	NATIVE		# TC BAILOUT; OCT code
POODOO		TCF	NATIVE		# TC POODOO; OCT code
GOPROG		TCF	NATIVE		# the GOJAM vector comes here
NEWPHASE	TCF	NATIVE		# TC NEWPHASE; OCT gppp (group g, phase ppp)
FRESHSTART	TCF	NATIVE		# V36

# --- the display (T4RUPT_PROGRAM.agc) and the keyboard (PINBALL) ---------------------------------
T4RUPT		TCF	NATIVE
KEYRUPT1	TCF	NATIVE		# from the KEYRUPT1 lead-in: enters CHARIN
CHARIN		TCF	NATIVE		# the job that works one key (priority 30)
NVSUB		TCF	NATIVE		# CAF VVNN; TC NVSUB: a program's display (L+1 busy, L+2 done)
NVSUBUSY	TCF	NATIVE		# CAF wakeadr; TC NVSUBUSY: sleep until KEY REL
ENDIDLE		TCF	NATIVE		# TC ENDIDLE: sleep until V34 (L+1), V33/PRO (L+2), data (L+3)
FLASHON		TCF	NATIVE		# TC FLASHON: VERB/NOUN flash on (a request to the crew)
FLASHOFF	TCF	NATIVE

NATIVE		TCF	NATIVE		# no native services: stop here

# --- P00 (GOTOPOOH) ---------------------------------------------------------------------------
GOTOP00H	CAF	P00DSP		# PROG 00, to be sent by T4RUPT
		TS	DSPTAB
		CAF	P00MODE
		TS	MODREG
		TC	ENDOFJOB
P00DSP		OCT	76512		# NOT("0" "0"): stored complemented = to be sent
P00MODE		OCT	0
