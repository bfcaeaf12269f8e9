# (filled in by the owner of components/guidance)
