# An unequipped intruder (the default): it flies its track whatever the ownship does.
name: none
tcas: null
