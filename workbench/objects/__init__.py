"""The proxies of the workbench's document objects (App::FeaturePython and its
kin), on one base class: objects.base. They need no GUI: documents holding
them open and recompute in freecadcmd."""
