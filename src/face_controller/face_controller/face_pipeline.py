"""activation vector -> simulated face -> rendered image -> AUs read back by our own extractor."""
from face_perception.action_units import AU_NAMES, AUMapping
from face_perception.extractor import AUExtractor, neutral_features


def render_neutral(model, renderer):
    """The model's neutral face, settled from rest and rendered frontally. Leaves the model at rest."""
    from face_sim.muscles import neutral_activation
    model.reset()
    model.settle(neutral_activation())
    image = renderer.render()
    model.reset()
    return image


def rendered_neutral_features(model, renderer):
    """The extractor features of the model's neutral render (`render_neutral`): the neutral its renders
    are read against (face_perception.neutral). Leaves the model at rest."""
    return neutral_features(render_neutral(model, renderer), 'the rendered neutral face')


def label_mapping(network=None):
    """The AU mapping that labels the renders and reads them back: the one `network`'s training data was
    labelled with where it records one, else face_controller/generation.yaml's."""
    from neuroface.paths import load_config
    domain = (network.metadata.get('label_mapping') if network is not None else None) or \
        load_config('face_controller/generation.yaml')['label_mapping']
    return AUMapping.for_domain(domain)


class FacePipeline:
    """One face model, one renderer (one GL context) and one IMAGE-mode extractor that reads the renders
    against the face's own neutral render, with `mapping` (default: the label mapping, `label_mapping`)."""

    def __init__(self, width=256, height=256, mapping=None):
        from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES
        from face_sim.renderer import FaceRenderer
        from face_sim.tissue import FaceModel
        self.actuator_names, self.muscle_names = list(ACTUATOR_NAMES), list(MUSCLE_NAMES)
        self.model = FaceModel()
        self.renderer = FaceRenderer(width, height, model=self.model)
        neutral_image = render_neutral(self.model, self.renderer)
        self.extractor = AUExtractor(running_mode='image', mapping=mapping or label_mapping(),
                                     neutral=neutral_features(neutral_image, 'the rendered neutral face'))
        # every feature the extractor reads off a render (the data set stores them all, see dataset.relabel)
        self.feature_names = sorted(self.extractor.extract(neutral_image).features)

    @staticmethod
    def describe():
        from face_sim.muscles import ACTUATOR_NAMES
        return {'actuator_names': list(ACTUATOR_NAMES), 'au_names': list(AU_NAMES)}

    def render(self, activation, head_rotation=None, settle_iterations=None):
        self.model.settle(activation, max_iterations=settle_iterations)
        return self.renderer.render(head_rotation=head_rotation)

    def render_and_extract(self, activation, head_rotation=None, settle_iterations=None):
        return self.extractor.extract(self.render(activation, head_rotation, settle_iterations))

    def close(self):
        self.extractor.close()
