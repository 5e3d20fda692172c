"""What every block builds on, and nothing of theirs: the validated-model base with its
one-line errors (:mod:`.base`), the per-aircraft declarations (:mod:`.aircraft`) and the
registries' discovery of their modules and plugins (:mod:`.discovery`)."""
