# Evaluates an exported .qsf and .sdc with stand-ins for the Quartus and
# SDC commands, and checks what a Quartus project needs.
# usage: tclsh check_project.tcl QSF SDC TOP PERIOD_NS PORT_BIT...
lassign $argv qsf sdc top period
set bits [lrange $argv 4 end]
array set global {}
array set location {}
array set virtual {}
set clocks {}
set delayed {}
set errors {}

proc opt {name arglist} {
    set i [lsearch -exact $arglist $name]
    if {$i < 0} { return "" }
    return [lindex $arglist [expr {$i + 1}]]
}
proc set_global_assignment {args} {
    global global
    set name [opt -name $args]
    set global($name) [lindex $args 2]
}
proc set_instance_assignment {args} {
    global virtual
    set name [opt -name $args]
    set to [opt -to $args]
    if {$name eq "VIRTUAL_PIN" && [lindex $args 2] eq "ON"} { set virtual($to) 1 }
}
proc set_location_assignment {loc args} {
    global location
    set location([opt -to $args]) $loc
}
proc get_ports {pattern} { return $pattern }
# A clock on a port ends with its target; a virtual clock has none.
proc create_clock {args} {
    global clocks
    set target [expr {[llength $args] % 2 ? [lindex $args end] : ""}]
    lappend clocks [list [opt -name $args] [opt -period $args] $target]
}
proc derive_clock_uncertainty {args} {}
proc set_input_delay {args} { global delayed; lappend delayed [list [opt -clock $args] [lindex $args end]] }
proc set_output_delay {args} { global delayed; lappend delayed [list [opt -clock $args] [lindex $args end]] }

source $qsf
source $sdc

proc expect {what got want} {
    global errors
    if {$got ne $want} { lappend errors "$what is '$got', expected '$want'" }
}
expect FAMILY [expr {[info exists global(FAMILY)] ? $global(FAMILY) : ""}] "Cyclone V"
expect DEVICE [expr {[info exists global(DEVICE)] ? $global(DEVICE) : ""}] "5CGXFC7C7F23C8"
expect TOP_LEVEL_ENTITY [expr {[info exists global(TOP_LEVEL_ENTITY)] ? $global(TOP_LEVEL_ENTITY) : ""}] $top
set evaluation [expr {[array size virtual] > 0}]
expect "number of clocks" [llength $clocks] [expr {$evaluation ? 1 : 2}]
lassign [lindex $clocks 0] cname cperiod ctarget
if {abs($cperiod - $period) > 0.0005} { lappend errors "clock period $cperiod, expected $period" }
expect "clock port" $ctarget clock
if {$evaluation} {
    # Virtual pins have no I/O paths: no delay may refer to them.
    expect "I/O delays of an evaluation project" [llength $delayed] 0
} else {
    lassign [lindex $clocks 1] vname vperiod vtarget
    expect "virtual clock target" $vtarget ""
    if {abs($vperiod - $period) > 0.0005} { lappend errors "virtual clock period $vperiod, expected $period" }
    if {[llength $delayed] == 0} { lappend errors "no I/O delays on a board" }
    foreach d $delayed {
        if {[lindex $d 0] ne $vname} { lappend errors "I/O delay on [lindex $d 1] against [lindex $d 0], not the virtual clock" }
    }
}
expect POWER_INPUT_FILE_TYPE [expr {[info exists global(POWER_INPUT_FILE_TYPE)] ? $global(POWER_INPUT_FILE_TYPE) : ""}] VCD
foreach bit $bits {
    if {![info exists location($bit)] && ![info exists virtual($bit)]} {
        lappend errors "no location or virtual pin for $bit"
    }
}
foreach {k v} [array get location] {
    if {[lsearch -exact $bits $k] < 0} { lappend errors "location for $k, which is no port" }
}
foreach d $delayed {
    set p [lindex $d 1]
    set base [regsub {\[\*\]$} $p ""]
    if {[lsearch -glob $bits "$base*"] < 0} { lappend errors "I/O delay on $p, which is no port" }
}
if {[llength $errors]} {
    foreach e $errors { puts stderr "FAIL: $e" }
    exit 1
}
puts "OK: $top, [llength $bits] port bits, clock $cperiod ns"
