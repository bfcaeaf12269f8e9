# (filled in by the owner of idl)
