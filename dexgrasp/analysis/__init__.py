"""Analyses a user runs on the hand model (RoM, workspace, Kapandji, linkages)."""
