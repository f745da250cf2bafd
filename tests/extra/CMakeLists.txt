# Tests with special builds (see each entry).
