# core/: see the folder's subdirectories.
