"""Compile the numba kernels of the face and the neck once, into their on-disk caches, and the renderer's GL
shaders into Mesa's (~/.cache/mesa_shader_cache: 0.4-0.6 s of CPU off each renderer's start), so that the first
graph, transfer or test after set-up does not spend its first seconds compiling (a cold simulator renders
fewer faces while its source already plays).  Run by setup.sh: `python -m neuroface_system.warm_up`."""
import time


def main():
    started = time.perf_counter()
    from face_sim.muscles import neutral_activation
    from face_sim.tissue import FaceModel
    from neck_controller.simulation import NeckSimulation
    face = FaceModel()
    face.step(neutral_activation())
    face.step(neutral_activation())     # the second frame carries the first's correction (node_limit_ratio)
    face.settle(neutral_activation(), max_iterations=20)
    face.inverted_elements()
    from face_sim.renderer import FaceRenderer
    FaceRenderer(64, 64, model=face).render()
    neck = NeckSimulation()
    neck.set_target(0.1, 0.0, 0.0, degrees=False)
    neck.run_for(0.05)
    print(f'numba kernels of the face and the neck, and the GL shaders, compiled and cached in {time.perf_counter() - started:.1f} s')


if __name__ == '__main__':
    main()
