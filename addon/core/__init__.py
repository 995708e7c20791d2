"""Lucent's renderer core: plain arrays in, pixels out. Nothing here reads bpy.data."""
