# The rtire command-line tool.
