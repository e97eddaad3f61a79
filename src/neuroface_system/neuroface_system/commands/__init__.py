"""Subcommands of the `neuroface` program that belong to no single package."""
