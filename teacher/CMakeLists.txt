# teacher library: see issue 5
