/* A control device with no controls, for testing `arco play` where there is no sound card.
 *
 * ALSA's `null` PCM plays into nothing, but RtAudio only lists ALSA's "default" device when the
 * "default" *control* device opens too, and without a card there is none. This plugin is that
 * control device: it opens, and holds no elements. A test's .asoundrc loads it with
 *
 *   pcm.!default { type null }
 *   ctl_type.arco_null { lib "/path/to/libasound_module_ctl_arco_null.so" }
 *   ctl.!default { type arco_null }
 */

#include <alsa/asoundlib.h>
#include <alsa/control_external.h>
#include <stdlib.h>
#include <string.h>

static void nullClose(snd_ctl_ext_t* ext) { free(ext); }
static int nullCount(snd_ctl_ext_t* ext) { (void)ext; return 0; }
static int nullList(snd_ctl_ext_t* ext, unsigned int offset, snd_ctl_elem_id_t* id)
{
    (void)ext, (void)offset, (void)id;
    return -EINVAL;
}
static snd_ctl_ext_key_t nullFind(snd_ctl_ext_t* ext, const snd_ctl_elem_id_t* id)
{
    (void)ext, (void)id;
    return SND_CTL_EXT_KEY_NOT_FOUND;
}
static int nullAttribute(snd_ctl_ext_t* ext, snd_ctl_ext_key_t key, int* type, unsigned int* acc, unsigned int* count)
{
    (void)ext, (void)key, (void)type, (void)acc, (void)count;
    return -EINVAL;
}
static int nullIntegerInfo(snd_ctl_ext_t* ext, snd_ctl_ext_key_t key, long* imin, long* imax, long* istep)
{
    (void)ext, (void)key, (void)imin, (void)imax, (void)istep;
    return -EINVAL;
}
static int nullRead(snd_ctl_ext_t* ext, snd_ctl_ext_key_t key, long* value)
{
    (void)ext, (void)key, (void)value;
    return -EINVAL;
}
static int nullWrite(snd_ctl_ext_t* ext, snd_ctl_ext_key_t key, long* value)
{
    (void)ext, (void)key, (void)value;
    return -EINVAL;
}
static int nullReadEvent(snd_ctl_ext_t* ext, snd_ctl_elem_id_t* id, unsigned int* mask)
{
    (void)ext, (void)id, (void)mask;
    return -EAGAIN;
}

static const snd_ctl_ext_callback_t nullCallbacks = {
    .close = nullClose,
    .elem_count = nullCount,
    .elem_list = nullList,
    .find_elem = nullFind,
    .get_attribute = nullAttribute,
    .get_integer_info = nullIntegerInfo,
    .read_integer = nullRead,
    .write_integer = nullWrite,
    .read_event = nullReadEvent,
};

SND_CTL_PLUGIN_DEFINE_FUNC(arco_null)
{
    (void)root, (void)conf;
    snd_ctl_ext_t* ext = calloc(1, sizeof *ext);
    if (!ext)
        return -ENOMEM;
    ext->version = SND_CTL_EXT_VERSION;
    ext->card_idx = 0;
    strcpy(ext->id, "arco_null");
    strcpy(ext->driver, "arco null");
    strcpy(ext->name, "Arco null control");
    strcpy(ext->longname, "Arco null control (tests without a sound card)");
    strcpy(ext->mixername, "none");
    ext->poll_fd = -1;
    ext->callback = &nullCallbacks;
    const int err = snd_ctl_ext_create(ext, name, mode);
    if (err < 0) {
        free(ext);
        return err;
    }
    *handlep = ext->handle;
    return 0;
}

SND_CTL_PLUGIN_SYMBOL(arco_null)
