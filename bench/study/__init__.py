"""The findings of the time-versus-error study, one module each (run by ``python -m bench``)."""
