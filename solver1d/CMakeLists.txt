# solver1d: the inclined-layer DAE on SUNDIALS IDA (issue 3).
