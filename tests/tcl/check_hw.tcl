# Evaluates an exported Platform Designer component (_hw.tcl) with
# stand-ins for the qsys commands, and checks it against the top level's
# ports: every port in exactly one interface, with its direction and width,
# each interface declared before its ports and complete for its type.
# usage: tclsh check_hw.tcl HW_TCL TOP NAME:DIR:WIDTH...
lassign $argv hw top
set want [lrange $argv 2 end]
set errors {}
array set kind {}
array set props {}
array set roles {}
array set seen {}
array set module {}
set files {}

proc package {args} {
    if {[lrange $args 0 1] ne {require -exact} || [lindex $args 2] ne "qsys"} {
        lappend ::errors "package: $args"
    }
}
proc set_module_property {name value} { set ::module($name) $value }
proc add_fileset {name type args} { lappend ::files [list fileset $name $type] }
proc set_fileset_property {set name value} { lappend ::files [list $set $name $value] }
proc add_fileset_file {args} { lappend ::files [list file {*}$args] }
proc add_interface {name type dir} { set ::kind($name) [list $type $dir] }
proc set_interface_property {name prop value} {
    if {![info exists ::kind($name)]} { lappend ::errors "property of undeclared interface $name" }
    set ::props($name,$prop) $value
}
proc add_interface_port {iface port role dir width} {
    if {![info exists ::kind($iface)]} { lappend ::errors "port $port in undeclared interface $iface" }
    if {[info exists ::seen($port)]} { lappend ::errors "port $port added twice" }
    set ::seen($port) [list $dir $width]
    lappend ::roles($iface) $role
}
source $hw


if {$module(NAME) ne $top} { lappend errors "NAME is $module(NAME), not $top" }
if {[lsearch -exact $files [list QUARTUS_SYNTH TOP_LEVEL $top]] < 0} { lappend errors "no synthesis top level" }
foreach p $want {
    lassign [split $p :] name dir width
    if {![info exists seen($name)]} { lappend errors "port $name is in no interface"; continue }
    lassign $seen($name) d w
    if {$d ne $dir || $w != $width} { lappend errors "port $name: $d $w, the Verilog says $dir $width" }
    unset seen($name)
}
foreach name [array names seen] { lappend errors "port $name is not in the Verilog" }
array set need {
    clock {clk} reset {reset}
    avalon_streaming {data valid ready startofpacket endofpacket}
    avalon {address write writedata read readdata} interrupt {irq}
}
foreach iface [array names kind] {
    set type [lindex $kind($iface) 0]
    foreach r $need($type) {
        if {[lsearch -exact $roles($iface) $r] < 0} { lappend errors "$iface ($type) has no $r" }
    }
    if {$type in {avalon_streaming avalon interrupt} && ![info exists props($iface,associatedClock)]} {
        lappend errors "$iface has no associated clock"
    }
}
if {$props(din,readyLatency) != 1} { lappend errors "din: ready latency $props(din,readyLatency)" }
if {[llength $errors]} {
    puts "FAIL: [join $errors {; }]"
    exit 1
}
puts "OK: [llength $want] ports in [array size kind] interfaces"
