# The coordinator (GA, hill climbing, dispatch over DDS) arrives with issue 4.
