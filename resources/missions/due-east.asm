; due-east — starter. This program reaches an orbit from LC-39A, but the wrong one: it flies
; leo.asm's ascent in the plane through the pad and its local north, and then turns that plane's
; normal round, so "ahead" (normal × up) points west. Westward it must first cancel the 408 m/s
; the turning Earth gave it, and it ends in a retrograde orbit (TM_INCL about 151°).
; Make it fly due east, into an orbit inclined 28.6°, the latitude of the pad.
        call guide_set_plane        ; the ascent plane's normal: the local north
        set r0, guide.normal        ; TODO: this turns the normal round: ahead becomes west
        set r1, guide.normal
        fset f0, -1.0
        call vec3_scale
        fset f0, 250.0
        call guide_ascent           ; the gravity turn until the apoapsis is 250 km; engine off
        call guide_coast_to_apoapsis
        fset f0, 30.0
        call guide_circularise      ; until the periapsis is within 30 km of the apoapsis
        halt

        include "guidance.asm"
