# Filename:	system.agc
# Purpose:	The operating layer of agc's project rope: erasable layout, interrupt lead-ins,
#		the entry points of the native interpreter, Executive, Waitlist, alarms and
#		restarts, the idle loop and P00.  A program includes this and adds its jobs,
#		tasks and its restart table RESTARTTAB (6 words: the address of each restart
#		group's table, or 0; docs/operating_layer.md).

$erasable.agc
$leadins.agc
$services.agc
$radar.agc
