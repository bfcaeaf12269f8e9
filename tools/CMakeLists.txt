# (filled in by the owner of tools)
