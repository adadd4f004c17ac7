# pvgrid_scene (VTK) and pvgrid_widgets (Qt + VTK) are added by their issues.
